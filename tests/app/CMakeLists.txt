# Tests of the `rescueplan` command, run as a subprocess: exit codes, messages, files left behind.
add_executable(app_tests
  cli_test.cpp
  pipeline_test.cpp
  solve_options_test.cpp
)
target_link_libraries(app_tests PRIVATE rescueplan::formulation nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE
  RESCUEPLAN_BINARY="$<TARGET_FILE:rescueplan>"
  RESCUEPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  RESCUEPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  RESCUEPLAN_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tests rescueplan)
rescueplan_warnings(app_tests)
gtest_discover_tests(app_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
