#pragma once
// The command-line options of the planning commands (solve, gap, bench paper), mapped onto the pipeline's
// plain option structs, with the pipeline's defaults shown in --help.

#include <CLI/CLI.hpp>

#include "pipeline/solve_options.h"
#include "smoothing/plan_smoothing.h"

namespace rescueplan::app {

// --allocation, --sequencing, --paths, RRT*, --objective, --distances, --seed, --time-limit and every GA,
// EGA, memetic and CMA-ES option. `options` must outlive the parse. `time_limit_help` says what
// --time-limit bounds in this command (solve's: the whole command, pipeline/stage_budget.h).
extern const char* const kWholeCommandTimeLimitHelp;
void add_method_options(CLI::App& command, pipeline::SolveOptions& options,
                        const std::string& time_limit_help = kWholeCommandTimeLimitHelp);

// --smooth ceres|none and the smoothing options below.
void add_smoothing_choice(CLI::App& command, pipeline::SolveOptions& options);

// --smooth-spacing, --accel, --lateral-accel, --air-turn-radius.
void add_smoothing_options(CLI::App& command, smoothing::PlanSmoothingOptions& options);

}  // namespace rescueplan::app
