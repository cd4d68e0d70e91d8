# Tests of the `rescueplan` command, run as a subprocess: exit codes, messages, files left behind.
add_executable(app_tests
  cli_test.cpp
  hostile_input_test.cpp
  pipeline_test.cpp
)
target_link_libraries(app_tests PRIVATE rescueplan::formulation nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE
  RESCUEPLAN_BINARY="$<TARGET_FILE:rescueplan>"
  RESCUEPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  RESCUEPLAN_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tests rescueplan)
rescueplan_warnings(app_tests)
gtest_discover_tests(app_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Wall-clock limits of the solvers, measured on the child process: each test takes its limit in seconds.
add_executable(time_limit_tests time_limit_test.cpp)
target_link_libraries(time_limit_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(time_limit_tests PRIVATE
  RESCUEPLAN_BINARY="$<TARGET_FILE:rescueplan>"
  RESCUEPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  RESCUEPLAN_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(time_limit_tests PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(time_limit_tests rescueplan)
rescueplan_warnings(time_limit_tests)
gtest_discover_tests(time_limit_tests TEST_PREFIX "time_limit." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES LABELS slow)
