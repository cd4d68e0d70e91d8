rescueplan_add_test(heuristics_tests
  allocation_test.cpp
  chromosome_test.cpp
  cmaes_test.cpp
  limit_tolerance_test.cpp
  mutation_test.cpp
  sequencing_test.cpp
  termination_test.cpp
  LIBS rescueplan::heuristics
)
