# The `rescueplan` command: one file per subcommand; the planning itself is rescueplan::pipeline.
add_executable(rescueplan
  bench_command.cpp
  bench_mission.cpp
  bench_replan.cpp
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
  plan_summary.cpp
  replan_command.cpp
  scenario_input.cpp
  seed_option.cpp
  simulate_command.cpp
  smooth_command.cpp
  solve_command.cpp
  solve_options_cli.cpp
  validate_command.cpp
  view_command.cpp
)
target_link_libraries(rescueplan PRIVATE
  rescueplan::pipeline rescueplan::replanning rescueplan::viewer rescueplan::interchange CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json)
rescueplan_warnings(rescueplan)

# The pictures (cairo): a solver part like the pipeline's (cmake/SolverModules.cmake).
rescueplan_solver_part(pictures rescueplan_app_pictures
  SOURCES charts.cpp picture_file.cpp plan_picture.cpp timeline_picture.cpp
  MODULE_SOURCES pictures_module.cpp
  STUB_SOURCES pictures_module_stubs.cpp
  LIBRARIES fmt::fmt PkgConfig::CAIRO
  DEPENDS rescueplan::formulation rescueplan::geometry)
rescueplan_use_solver_part(rescueplan rescueplan_app_pictures)

# The executable loads its solver parts when a command first needs one (core/solver_module.h), so that a
# command starts in milliseconds instead of resolving a hundred shared libraries: it links their stubs, not
# their libraries, and exports its own code, which the modules call. Every object of its rescueplan libraries
# is kept (--whole-archive), as a module may call what the executable itself never does.
set_target_properties(rescueplan PROPERTIES RESCUEPLAN_SOLVERS_ON_DEMAND ON ENABLE_EXPORTS ON)
set(whole_libraries rescueplan_core rescueplan_geometry rescueplan_formulation rescueplan_exact
    rescueplan_heuristics rescueplan_paths rescueplan_smoothing rescueplan_validation rescueplan_pipeline
    rescueplan_replanning rescueplan_viewer rescueplan_interchange)
set(whole_files)
foreach(library IN LISTS whole_libraries)
  list(APPEND whole_files "$<TARGET_FILE:${library}>")
endforeach()
target_link_options(rescueplan PRIVATE "LINKER:--whole-archive" ${whole_files} "LINKER:--no-whole-archive")
get_property(solver_modules GLOBAL PROPERTY RESCUEPLAN_SOLVER_MODULES)
add_dependencies(rescueplan ${whole_libraries} ${solver_modules})
