rescueplan_add_test(pipeline_tests
  mission_test.cpp
  solve_test.cpp
  stage_budget_test.cpp
  LIBS rescueplan::pipeline
)
