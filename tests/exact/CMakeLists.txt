# The exact methods: Held-Karp, subset DP, CBC MILP and Ipopt bounds, against brute force and known optima.
add_executable(exact_tests
  brute_force.cpp
  held_karp_test.cpp
  lower_bounds_test.cpp
  milp_test.cpp
  exact_dp_test.cpp
  gap_report_test.cpp
)
target_link_libraries(exact_tests PRIVATE rescueplan::formulation GTest::gtest_main fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(exact_tests PRIVATE RESCUEPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
rescueplan_warnings(exact_tests)
gtest_discover_tests(exact_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
