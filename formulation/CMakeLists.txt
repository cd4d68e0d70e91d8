# rescueplan::formulation: the scenario and plan model, their files, the objective and the termination
# condition every method shares. The exact solvers are rescueplan::exact (exact/).
add_library(rescueplan_formulation STATIC
  assignment.cpp
  atomic_file.cpp
  benchmark_io.cpp
  constructive_check.cpp
  evaluate.cpp
  geometry_profiles.cpp
  instance.cpp
  json_document.cpp
  mission_events.cpp
  known_fields.cpp
  load_instance.cpp
  obvious_infeasibility.cpp
  plan.cpp
  plan_builder.cpp
  plan_io.cpp
  route_clock.cpp
  scenario_generator.cpp
  scenario_io.cpp
  sortie_cut_search.cpp
  sortie_schedule.cpp
  termination.cpp
  travel_matrices.cpp
)
add_library(rescueplan::formulation ALIAS rescueplan_formulation)
target_include_directories(rescueplan_formulation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_formulation
  PUBLIC rescueplan::core rescueplan::geometry fmt::fmt
  PRIVATE nlohmann_json::nlohmann_json)
rescueplan_warnings(rescueplan_formulation)

add_subdirectory(exact)
