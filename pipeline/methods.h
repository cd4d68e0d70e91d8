#pragma once
// The registry of allocation methods (one row per method: its name, the sequencing it gets by default, how
// it runs) and the first two stages of a run: allocation, then sequencing, with one generator seeded by
// options.seed and every option and the seed recorded in the result's method record.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "core/random.h"
#include "formulation/assignment.h"
#include "formulation/instance.h"
#include "formulation/travel_matrices.h"
#include "pipeline/solve_options.h"

namespace rescueplan::pipeline {

const char* name_of(Allocation allocation);
std::optional<Allocation> allocation_from_name(const std::string& name);
const std::vector<std::string>& allocation_names();  // registry order

const char* name_of(Sequencing sequencing);
const char* name_of(LegKind paths);
const char* name_of(Smoothing smoothing);

// cmaes for the paper's pipeline (ega, ga, kmeans, random), whose routes CMA-ES may shorten; none for the
// methods that order their routes themselves (exact, milp, memetic, constructive).
Sequencing default_sequencing(Allocation allocation);
// options.sequencing, else the allocation's default.
Sequencing sequencing_of(const SolveOptions& options);

struct MethodRun {
  SolveResult allocation;  // before sequencing
  SolveResult result;      // after sequencing, with the whole method record
  std::vector<double> convergence;        // GA/EGA: best fitness so far per generation (the paper's Fig. 4)
  // A valid bound on the optimum from the method itself (CBC's best bound, branch-and-price's), and its name.
  std::optional<double> method_bound;
  std::string method_bound_name;
  // Why no plan can exist, found before any search (formulation/obvious_infeasibility.h); when not empty the
  // method did not run and the result is an empty infeasible assignment with these reasons.
  std::vector<std::string> infeasible_on_its_face;
};

using Clock = std::chrono::steady_clock;

// The allocation stage, drawing from `rng` (seeded by options.seed). A time limit counts from `started`.
// Throws std::invalid_argument on invalid options.
MethodRun allocate(const Instance& instance, const TravelMatrices& travel, const SolveOptions& options, Rng& rng,
                   Clock::time_point started);
// The same within `budget_s` seconds from now (0: the methods' own stopping rules only), when the caller
// shares the time limit among later stages too (pipeline/stage_budget.h).
MethodRun allocate_within(const Instance& instance, const TravelMatrices& travel, const SolveOptions& options, Rng& rng,
                          double budget_s);
// The sequencing stage: run.result re-sequenced where sequencing_of(options) says so, continuing the
// allocation's generator. With a deadline CMA-ES stops there and keeps the best orders found.
void sequence(const Instance& instance, const TravelMatrices& travel, const SolveOptions& options, Rng& rng,
              MethodRun& run, std::optional<Clock::time_point> deadline = std::nullopt);
// The plan's method record: the stages' choices, the seed, the time limit, the RRT* options when they
// apply, then everything the methods recorded.
void record_method(const SolveOptions& options, SolveResult& result);

// Both stages and the method record, runtime_s covering both: what `gap` and `bench` measure.
MethodRun run_method(const Instance& instance, const TravelMatrices& travel, const SolveOptions& options,
                     Clock::time_point started = Clock::now());

}  // namespace rescueplan::pipeline
