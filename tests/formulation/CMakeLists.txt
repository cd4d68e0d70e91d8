# Tests of rescueplan::formulation: scenario, plan and benchmark readers and writers, the evaluator, the
# generator and its random source.
add_executable(formulation_tests
  atomic_file_test.cpp
  benchmark_io_test.cpp
  evaluate_test.cpp
  hostile_input_test.cpp
  obvious_infeasibility_test.cpp
  plan_io_test.cpp
  random_test.cpp
  scenario_generator_test.cpp
  scenario_io_test.cpp
)
target_link_libraries(formulation_tests PRIVATE rescueplan::formulation GTest::gtest_main)
target_compile_definitions(formulation_tests PRIVATE
  RESCUEPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
rescueplan_warnings(formulation_tests)
gtest_discover_tests(formulation_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
