# smoothing_tests: the smoother, its cost terms' derivatives, the Ipopt cross-check and the speed profile.
include(GoogleTest)
add_executable(smoothing_tests
  cost_terms_test.cpp
  cross_check_test.cpp
  path_checks_test.cpp
  smoother_test.cpp
  speed_profile_test.cpp
)
# Ceres only for the derivative checks of the internal functors.
target_link_libraries(smoothing_tests PRIVATE rescueplan::smoothing Ceres::ceres GTest::gtest_main)
rescueplan_warnings(smoothing_tests)
gtest_discover_tests(smoothing_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
