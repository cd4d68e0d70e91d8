# Tests of rescueplan::core: the random generator.
rescueplan_add_test(core_tests
  random_test.cpp
  LIBS rescueplan::core
)
