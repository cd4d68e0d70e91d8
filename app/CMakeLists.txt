# The `rescueplan` command: one file per subcommand.
add_executable(rescueplan
  bench_command.cpp
  charts.cpp
  check_command.cpp
  curvature_chart.cpp
  distances_command.cpp
  gap_command.cpp
  generate_command.cpp
  main.cpp
  methods.cpp
  output_files.cpp
  plan_picture.cpp
  plan_summary.cpp
  scenario_input.cpp
  seed_option.cpp
  certificate_step.cpp
  smooth_command.cpp
  smoothing_step.cpp
  solve_command.cpp
  validate_command.cpp
  validation_step.cpp
)
target_link_libraries(rescueplan PRIVATE
  rescueplan::formulation rescueplan::heuristics rescueplan::smoothing rescueplan::validation CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json PkgConfig::CAIRO)
rescueplan_warnings(rescueplan)
