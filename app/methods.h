#pragma once
// The methods `solve` (and `gap`) can run, chosen by name on the command line, with every option of the
// paper's heuristics exposed and recorded.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "formulation/assignment.h"
#include "formulation/travel_matrices.h"
#include "heuristics/genetic_options.h"
#include "heuristics/kmeans_allocation.h"
#include "heuristics/memetic/memetic_options.h"
#include "heuristics/rrt/rrt_legs.h"
#include "heuristics/sequencing.h"

namespace rescueplan::app {

struct MethodChoice {
  std::string allocation = "ega";
  // Empty: the allocation's own default (default_sequencing()); "none" or "cmaes" when asked for.
  std::string sequencing;
  std::string paths = "geodesic";
  std::string objective = "makespan";
  std::string distances = "geodesic";
  std::uint64_t seed = 1;
  // The whole command's budget; 0: the method's own stopping rule only. solve_with gives the allocation what
  // is left of it since `started`.
  double time_limit_s = 0.0;

  heuristics::GaOptions ga;    // the standard GA (mutation rate 0.2)
  heuristics::EgaOptions ega;  // the paper's EGA (mu0 0.5)
  heuristics::KMeansOptions kmeans;
  heuristics::SequencingOptions cmaes;
  heuristics::RrtOptions rrt = [] {
    // An iteration budget by default: a time budget makes paths depend on the machine.
    heuristics::RrtOptions r;
    r.iterations = 2000;
    return r;
  }();
  heuristics::memetic::MemeticOptions memetic = [] {
    // Stopped by a count, not the clock, so that the same seed gives the same plan on any machine.
    heuristics::memetic::MemeticOptions m;
    m.time_limit_s = 0.0;
    m.max_iterations = 20000;
    m.max_iterations_no_improvement = 4000;
    return m;
  }();

  void add_to(CLI::App& command);
  DistanceModel distance_model() const {
    return distances == "euclidean" ? DistanceModel::euclidean : DistanceModel::geodesic;
  }
};

struct MethodRun {
  SolveResult allocation;  // before sequencing
  std::optional<double> milp_best_bound;  // CBC's proven bound on the optimum, when the MILP ran and found one
  SolveResult result;
  std::vector<double> convergence;  // GA/EGA: best fitness so far per generation (the paper's Fig. 4)
};

// Runs the chosen allocation, then the sequencing, with one generator seeded by `choice.seed`; records
// every option and the seed in result.method. A time limit counts from `started`. Throws
// std::invalid_argument on invalid options.
MethodRun solve_with(const Instance& instance, const TravelMatrices& travel, const MethodChoice& choice,
                     std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now());

const std::vector<std::string>& allocation_names();

// "cmaes" for the paper's pipeline (ega, ga, kmeans, random), whose routes CMA-ES may shorten; "none" for the
// methods that order their routes themselves (exact, milp, memetic, constructive).
std::string default_sequencing(const std::string& allocation);

// The seed as the heuristics record it: -1 (not recorded) when it does not fit their signed field.
std::int64_t recorded_seed(std::uint64_t seed);

}  // namespace rescueplan::app
