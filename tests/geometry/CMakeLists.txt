rescueplan_add_test(geometry_tests
  obstacles_test.cpp
  clearance_test.cpp
  shortest_paths_test.cpp
  geodesic_matrix_test.cpp
  sampling_test.cpp
  random_scene_properties_test.cpp
  independent_reference_test.cpp
  turning_radius_test.cpp
  enclosing_circle_test.cpp
  LIBS rescueplan::geometry
)
