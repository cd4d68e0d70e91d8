add_executable(validation_tests
  curvature_test.cpp
  fault_injection_test.cpp
  fixture_test.cpp
  separation_test.cpp
)
target_link_libraries(validation_tests PRIVATE rescueplan::validation rescueplan::formulation GTest::gtest_main)
rescueplan_warnings(validation_tests)
gtest_discover_tests(validation_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
