#pragma once
// Each subcommand registers itself on the top-level app and sets `run` to the work to do after parsing.

#include <functional>

#include <CLI/CLI.hpp>

namespace rescueplan::app {

// Returns the process exit code: 0 done, 1 done but the result is negative (e.g. violations), 2 bad input.
using Action = std::function<int()>;

void add_gap_command(CLI::App& app, Action& run);
void add_generate_command(CLI::App& app, Action& run);
void add_bench_command(CLI::App& app, Action& run);
// `bench mission`, a subcommand of `bench` (app/bench_mission.cpp).
void add_bench_mission_command(CLI::App& bench, Action& run);
// `bench replan` (app/bench_replan.cpp).
void add_bench_replan_command(CLI::App& bench, Action& run);
void add_check_command(CLI::App& app, Action& run);
void add_distances_command(CLI::App& app, Action& run);
void add_export_command(CLI::App& app, Action& run);
void add_import_command(CLI::App& app, Action& run);
void add_smooth_command(CLI::App& app, Action& run);
void add_replan_command(CLI::App& app, Action& run);
void add_simulate_command(CLI::App& app, Action& run);
void add_solve_command(CLI::App& app, Action& run);
void add_validate_command(CLI::App& app, Action& run);
void add_view_command(CLI::App& app, Action& run);

}  // namespace rescueplan::app
