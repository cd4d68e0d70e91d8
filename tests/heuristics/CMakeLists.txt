# Tests of rescueplan::heuristics.
add_executable(heuristics_tests
  allocation_test.cpp
  chromosome_test.cpp
  cmaes_test.cpp
  mutation_test.cpp
  sequencing_test.cpp
)
target_link_libraries(heuristics_tests PRIVATE rescueplan::heuristics GTest::gtest_main)
rescueplan_warnings(heuristics_tests)
gtest_discover_tests(heuristics_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
