# rescueplan::exact: the proven optimum (DP over subsets), the CBC MILP, the valid lower bounds and the gap
# report. The methods that run CBC, CLP and Ipopt are the solver part rescueplan_exact_lp below.
add_library(rescueplan_exact STATIC
  assignment_bound.cpp
  distinct_vehicles_bound.cpp
  exact_dp.cpp
  gap_report.cpp
  held_karp.cpp
  hungarian.cpp
  latency_bound.cpp
  lp_method_options.cpp
  lower_bounds.cpp
  capacity_cuts.cpp
  subset_row_cuts.cpp
  ng_growth.cpp
  pricing_slots.cpp
  labelling_pricer.cpp
  route_enumeration.cpp
  route_table.cpp
  vehicle_plans.cpp
  sortie_workload_bound.cpp
  walk_bound.cpp
)
add_library(rescueplan::exact ALIAS rescueplan_exact)
target_include_directories(rescueplan_exact PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_exact
  PUBLIC rescueplan::formulation
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
rescueplan_warnings(rescueplan_exact)

# The methods that run CBC, CLP or Ipopt: a solver part, loaded by the executable when first used
# (cmake/SolverModules.cmake).
rescueplan_solver_part(exact rescueplan_exact_lp
  SOURCES milp.cpp milp_cbc.cpp milp_model.cpp branch_and_price.cpp column_generation.cpp route_master.cpp
          set_partitioning_bound.cpp
  MODULE_SOURCES exact_module.cpp
  STUB_SOURCES exact_module_stubs.cpp
  LIBRARIES fmt::fmt PkgConfig::CBC PkgConfig::IPOPT
  DEPENDS rescueplan::formulation
  CALLS rescueplan_exact)
rescueplan_use_solver_part(rescueplan_exact rescueplan_exact_lp)
