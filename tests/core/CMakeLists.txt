# Tests of rescueplan::core: the random generator, the distance matrix and the markup escape.
rescueplan_add_test(core_tests
  distance_matrix_test.cpp
  markup_escape_test.cpp
  random_test.cpp
  LIBS rescueplan::core
)
