# smoothing_tests: the smoother, its cost terms' derivatives, the Ipopt cross-check and the speed profile.
rescueplan_add_test(smoothing_tests
  cost_terms_test.cpp
  cross_check_test.cpp
  plan_smoothing_test.cpp
  smoother_test.cpp
  speed_profile_test.cpp
  # Ceres only for the derivative checks of the internal functors.
  LIBS rescueplan::smoothing Ceres::ceres
)
