# rescueplan::exact: the proven optimum (DP over subsets), the CBC MILP, the valid lower bounds and the gap
# report. Only this target links CBC, Clp and Ipopt.
add_library(rescueplan_exact STATIC
  assignment_bound.cpp
  distinct_vehicles_bound.cpp
  exact_dp.cpp
  gap_report.cpp
  held_karp.cpp
  hungarian.cpp
  latency_bound.cpp
  lower_bounds.cpp
  milp.cpp
  milp_cbc.cpp
  milp_model.cpp
  branch_and_price.cpp
  capacity_cuts.cpp
  subset_row_cuts.cpp
  column_generation.cpp
  ng_growth.cpp
  pricing_slots.cpp
  route_master.cpp
  labelling_pricer.cpp
  route_enumeration.cpp
  route_table.cpp
  vehicle_plans.cpp
  set_partitioning_bound.cpp
  sortie_workload_bound.cpp
  walk_bound.cpp
)
add_library(rescueplan::exact ALIAS rescueplan_exact)
target_include_directories(rescueplan_exact PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_exact
  PUBLIC rescueplan::formulation
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json PkgConfig::CBC PkgConfig::IPOPT)
rescueplan_warnings(rescueplan_exact)
