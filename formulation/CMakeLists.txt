# rescueplan::formulation: the scenario and plan model, their files, and (later) the exact solvers.
add_library(rescueplan_formulation STATIC
  assignment.cpp
  atomic_file.cpp
  benchmark_io.cpp
  constructive_check.cpp
  evaluate.cpp
  exact/exact_dp.cpp
  exact/gap_report.cpp
  exact/held_karp.cpp
  exact/lower_bounds.cpp
  exact/milp.cpp
  exact/route_table.cpp
  exact/walk_bound.cpp
  instance.cpp
  load_instance.cpp
  plan.cpp
  plan_builder.cpp
  plan_io.cpp
  scenario_generator.cpp
  scenario_io.cpp
  travel_matrices.cpp
)
add_library(rescueplan::formulation ALIAS rescueplan_formulation)
target_include_directories(rescueplan_formulation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_formulation
  PUBLIC rescueplan::geometry fmt::fmt
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::CBC PkgConfig::IPOPT)
rescueplan_warnings(rescueplan_formulation)
