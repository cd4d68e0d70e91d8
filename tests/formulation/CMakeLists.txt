# Tests of rescueplan::formulation: scenario, plan and benchmark readers and writers, the evaluator, the
# generator, the geometry profiles, and the refusals of hostile input.
rescueplan_add_test(formulation_tests
  atomic_file_test.cpp
  benchmark_io_test.cpp
  evaluate_test.cpp
  geometry_profiles_test.cpp
  hostile_input_test.cpp
  obvious_infeasibility_test.cpp
  plan_io_test.cpp
  scenario_generator_test.cpp
  scenario_io_test.cpp
  sortie_cut_search_test.cpp
  sortie_schedule_test.cpp
  LIBS rescueplan::formulation
)
