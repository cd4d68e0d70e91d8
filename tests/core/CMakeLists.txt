# Tests of rescueplan::core: the random generator and the distance matrix.
rescueplan_add_test(core_tests
  distance_matrix_test.cpp
  random_test.cpp
  LIBS rescueplan::core
)
