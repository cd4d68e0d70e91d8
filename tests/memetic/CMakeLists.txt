rescueplan_add_test(memetic_tests
  bounded_delta_test.cpp
  islands_test.cpp
  offspring_batch_test.cpp
  local_search_test.cpp
  memetic_test.cpp
  mission_scoring_test.cpp
  mission_test.cpp
  nearest_neighbour_tour_test.cpp
  or_opt_test.cpp
  relocate_test.cpp
  resequence_route_test.cpp
  spatial_order_test.cpp
  split_test.cpp
  swap_star_test.cpp
  swap_tasks_test.cpp
  transfer_task_test.cpp
  two_opt_star_test.cpp
  two_opt_test.cpp
  LIBS rescueplan::heuristics
)
target_compile_definitions(memetic_tests PRIVATE RESCUEPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
