rescueplan_add_test(pipeline_tests
  solve_test.cpp
  LIBS rescueplan::pipeline
)
