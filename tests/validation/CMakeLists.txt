rescueplan_add_test(validation_tests
  fault_injection_test.cpp
  fixture_test.cpp
  route_checks_test.cpp
  separation_test.cpp
  LIBS rescueplan::validation rescueplan::formulation rescueplan::paths
)
