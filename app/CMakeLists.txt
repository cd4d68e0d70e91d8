# The `rescueplan` command: one file per subcommand; the planning itself is rescueplan::pipeline.
add_executable(rescueplan
  bench_command.cpp
  bench_mission.cpp
  bench_replan.cpp
  charts.cpp
  check_command.cpp
  curvature_chart.cpp
  distances_command.cpp
  export_command.cpp
  gap_command.cpp
  generate_command.cpp
  import_command.cpp
  main.cpp
  origin_option.cpp
  output_files.cpp
  picture_file.cpp
  plan_picture.cpp
  plan_summary.cpp
  replan_command.cpp
  scenario_input.cpp
  seed_option.cpp
  simulate_command.cpp
  smooth_command.cpp
  solve_command.cpp
  solve_options_cli.cpp
  timeline_picture.cpp
  validate_command.cpp
  view_command.cpp
)
target_link_libraries(rescueplan PRIVATE
  rescueplan::pipeline rescueplan::replanning rescueplan::viewer rescueplan::interchange CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json PkgConfig::CAIRO)
rescueplan_warnings(rescueplan)
