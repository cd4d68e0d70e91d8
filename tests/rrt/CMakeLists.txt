rescueplan_add_test(rrt_tests
  rrt_legs_test.cpp
  LIBS rescueplan::heuristics rescueplan::formulation
)
