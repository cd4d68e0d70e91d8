# The paths stage: geodesic and Informed-RRT* legs (`ctest -R paths` for the module, `-R RrtLegs` for the RRT* cases).
rescueplan_add_test(paths_tests
  rrt_legs_test.cpp
  shared_profiles_test.cpp
  LIBS rescueplan::paths rescueplan::formulation
)
