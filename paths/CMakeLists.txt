add_library(rescueplan_paths STATIC
  geodesic_legs.cpp
  rrt_legs.cpp
)
add_library(rescueplan::paths ALIAS rescueplan_paths)
target_include_directories(rescueplan_paths PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_paths
  PUBLIC rescueplan::formulation
  PRIVATE fmt::fmt)
rescueplan_warnings(rescueplan_paths)

# OMPL's Informed-RRT*: a solver part, loaded by the executable when first used (cmake/SolverModules.cmake).
rescueplan_solver_part(rrt rescueplan_paths_rrt
  SOURCES informed_rrt_star.cpp
  MODULE_SOURCES rrt_module.cpp
  STUB_SOURCES rrt_module_stubs.cpp
  LIBRARIES fmt::fmt rescueplan::ompl
  DEPENDS rescueplan::formulation)
rescueplan_use_solver_part(rescueplan_paths rescueplan_paths_rrt)
