#pragma once
// A makespan-aware memetic solver for the heterogeneous fleet: HGS-CVRP's hybrid genetic search
// (Vidal 2022) on giant tours, decoded by an exact heterogeneous split (split.h) and improved by the local
// search of local_search.h under penalties with adaptive weights (cost_evaluator.h), with diversity
// management (population.h) and restarts. Under the mission model (sorties, deadlines, latency) routes are
// scored by their best sortie cut (mission_route.h). The population and its search are an Island
// (island.h); it educates its offspring in batches, in parallel (MemeticOptions::offspring_batch), and
// with MemeticOptions::islands > 1 that many run in parallel and exchange their best.
// docs/heuristics.md, "Memetic", "Islands" and "Offspring in batches".

#include <cstdint>
#include <string>
#include <vector>

#include "core/random.h"
#include "formulation/assignment.h"
#include "heuristics/memetic/memetic_options.h"

namespace rescueplan::heuristics::memetic {

// One improvement of the best feasible solution.
struct CurvePoint {
  double time_s = 0.0;
  std::int64_t iteration = 0;  // offspring generated before it (0: initial population)
  double makespan_s = 0.0;
  double total_distance_m = 0.0;
  double weighted_latency_s = 0.0;  // under the mission model only (0 otherwise)
};

struct MemeticResult {
  SolveResult result;            // the best feasible solution found (else the least-penalised infeasible one)
  std::vector<CurvePoint> curve;  // best-so-far, one point per improvement
  std::int64_t iterations = 0;   // offspring generated
  double first_offspring_s = -1.0;  // when the first offspring was generated (-1: none)
  int restarts = 0;
  std::string stop_reason;  // "time_limit", "max_iterations" or "no_improvement"
};

// Status feasible when a feasible solution was found; otherwise infeasible with the first violation, or
// timeout when the time limit stopped the run. Throws std::invalid_argument for invalid options. Method
// record: "allocation": "memetic", "objective", "seed", every option under "memetic.", and "stop_reason",
// "memetic.iterations", "memetic.restarts".
MemeticResult run_memetic(const Instance& instance, const TravelMatrices& travel, const MemeticOptions& options, Rng& rng);

// run_memetic's SolveResult.
SolveResult solve_memetic(const Instance& instance, const TravelMatrices& travel, const MemeticOptions& options, Rng& rng);

}  // namespace rescueplan::heuristics::memetic
