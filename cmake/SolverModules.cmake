# rescueplan_solver_part(NAME TARGET SOURCES ... MODULE_SOURCES ... STUB_SOURCES ... LIBRARIES ... DEPENDS ...):
# a part of the pipeline that needs a heavy solver library (core/solver_module.h), built once as
# position-independent objects (SOURCES) and linked two ways:
# - the static library TARGET, which links the solver LIBRARIES: what tests and benchmarks use;
# - the module rescueplan-NAME.so (the objects and the entry table of MODULE_SOURCES), which the executable
#   loads on first use through the stubs of STUB_SOURCES, the static library TARGET_on_demand.
# DEPENDS: the rescueplan libraries below the part that it calls; CALLS: the library that uses the part, where
# the part calls it too (a cycle of static libraries, which CMake repeats on the link line). The module links
# none of them: it calls the executable's own code, which the executable exports (app/CMakeLists.txt).
# The rescueplan library that calls the part links it with rescueplan_use_solver_part().
function(rescueplan_solver_part name target)
  cmake_parse_arguments(PART "" "" "SOURCES;MODULE_SOURCES;STUB_SOURCES;LIBRARIES;DEPENDS;CALLS" ${ARGN})
  set(hidden POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  add_library(${target}_objects OBJECT ${PART_SOURCES})
  set_target_properties(${target}_objects PROPERTIES ${hidden})
  target_link_libraries(${target}_objects PUBLIC ${PART_DEPENDS} PRIVATE ${PART_LIBRARIES})
  rescueplan_warnings(${target}_objects)

  add_library(${target} STATIC $<TARGET_OBJECTS:${target}_objects>)
  target_link_libraries(${target} PUBLIC ${PART_DEPENDS} ${PART_CALLS} PRIVATE ${PART_LIBRARIES})

  # The entry table is compiled on its own: in the static library, tables of several parts would collide.
  add_library(${target}_table OBJECT ${PART_MODULE_SOURCES})
  set_target_properties(${target}_table PROPERTIES ${hidden})
  target_link_libraries(${target}_table PRIVATE ${PART_DEPENDS} ${PART_LIBRARIES})
  rescueplan_warnings(${target}_table)

  add_library(rescueplan-${name} MODULE $<TARGET_OBJECTS:${target}_objects> $<TARGET_OBJECTS:${target}_table>)
  set_target_properties(rescueplan-${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_link_libraries(rescueplan-${name} PRIVATE ${PART_LIBRARIES})
  set_property(GLOBAL APPEND PROPERTY RESCUEPLAN_SOLVER_MODULES rescueplan-${name})

  add_library(${target}_on_demand STATIC ${PART_STUB_SOURCES})
  target_link_libraries(${target}_on_demand PUBLIC ${PART_DEPENDS} rescueplan::core)
  rescueplan_warnings(${target}_on_demand)
endfunction()

# Links the solver part PART into the rescueplan library LIBRARY: its static library, or, in a target whose
# property RESCUEPLAN_SOLVERS_ON_DEMAND is set (the executable), its stubs.
function(rescueplan_use_solver_part library part)
  target_link_libraries(${library} PRIVATE
    $<IF:$<BOOL:$<TARGET_PROPERTY:RESCUEPLAN_SOLVERS_ON_DEMAND>>,${part}_on_demand,${part}>)
endfunction()
