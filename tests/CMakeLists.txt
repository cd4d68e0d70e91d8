# One GoogleTest executable per module. Add a module's tests with
#   rescueplan_add_test(<module>_tests <sources>... LIBS <libraries>...)
# ctest names each test "<executable>.<Suite>.<Test>", so `ctest -R <module>` selects a module.
include(GoogleTest)

function(rescueplan_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LIBS")
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  rescueplan_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endfunction()

rescueplan_add_test(geometry_tests
  geometry/obstacles_test.cpp
  geometry/clearance_test.cpp
  geometry/shortest_paths_test.cpp
  geometry/distance_matrix_test.cpp
  geometry/sampling_test.cpp
  geometry/random_scene_properties_test.cpp
  geometry/independent_reference_test.cpp
  LIBS rescueplan::geometry
)
