# The exact methods: Held-Karp, subset DP, CBC MILP and Ipopt bounds, against brute force and known optima.
rescueplan_add_test(exact_tests
  brute_force.cpp
  held_karp_test.cpp
  lower_bounds_test.cpp
  milp_test.cpp
  exact_dp_test.cpp
  gap_report_test.cpp
  LIBS rescueplan::exact fmt::fmt nlohmann_json::nlohmann_json
)
target_compile_definitions(exact_tests PRIVATE RESCUEPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  RESCUEPLAN_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
