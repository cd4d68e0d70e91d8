# The `rescueplan` command: one file per subcommand.
add_executable(rescueplan
  check_command.cpp
  generate_command.cpp
  main.cpp
  scenario_input.cpp
)
target_link_libraries(rescueplan PRIVATE rescueplan::formulation CLI11::CLI11 fmt::fmt)
rescueplan_warnings(rescueplan)
