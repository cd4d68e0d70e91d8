# Tests of the `rescueplan` command, run as a subprocess: exit codes, messages, files left behind.
set(command_binary RESCUEPLAN_BINARY="$<TARGET_FILE:rescueplan>")

rescueplan_add_test(app_tests
  cli_test.cpp
  replan_cli_test.cpp
  hostile_input_test.cpp
  pipeline_test.cpp
  solve_options_test.cpp
  solver_modules_test.cpp
  LIBS rescueplan::formulation nlohmann_json::nlohmann_json
  DEPENDS rescueplan
  # Whole solve/gap/bench runs of every method, a minute or so each on a loaded machine.
  SLOW SolveCommand.SameSeedGivesTheSameBytes GapCommand.* BenchCommand.* Methods/EveryMethod.*
)
target_compile_definitions(app_tests PRIVATE ${command_binary})

# Wall-clock limits of the solvers, measured on the child process: each test takes its limit in seconds.
rescueplan_add_test(time_limit_tests
  time_limit_test.cpp
  LIBS nlohmann_json::nlohmann_json
  DEPENDS rescueplan
  SLOW *
)
target_compile_definitions(time_limit_tests PRIVATE ${command_binary})
target_include_directories(time_limit_tests PRIVATE ${PROJECT_SOURCE_DIR})
