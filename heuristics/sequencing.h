#pragma once
// Sequencing (the paper's Section 3.3): CMA-ES over random keys reorders each vehicle's tasks to shorten its
// route. The allocation is kept; only visiting orders change, and a route is never made longer.

#include <chrono>
#include <cstdint>
#include <optional>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/random.h"
#include "formulation/assignment.h"
#include "formulation/objective.h"
#include "heuristics/cmaes.h"

namespace rescueplan::heuristics {

struct SequencingOptions {
  double sigma0 = 0.3;  // initial step in key space; keys of the input order are (i + 0.5) / n
  int restarts = 1000;  // further CMA-ES runs after the first, each from uniform random keys, while the
                        // budget lasts (in practice the budget ends the restarts)
  int population_growth = 1;  // lambda multiplied by this at each restart (2: IPOP-CMA-ES; 1: same lambda)
  std::int64_t evaluations_per_task2 = 200;  // route budget: this * n^2 evaluations over all runs (n >= 2)
  // lambda 0: 4 + floor(3 ln n); max_evaluations is set per run from the budget left. The flat-fitness
  // escape is off: a random-key fitness is piecewise constant, ties are the rule, and many short restarts
  // find optimal orders more often than enlarging sigma (docs/heuristics.md, "Sequencing").
  CmaesOptions cmaes = [] {
    CmaesOptions c;
    c.flat_fitness_escape = false;
    return c;
  }();
  std::int64_t seed = -1;  // recorded only (the Rng passed in must come from it); -1: not recorded
  // What a route's order is scored by. In the paper's model (one sortie, no deadlines) every objective
  // is served by the shortest route; with sorties, deadlines or latency, each order is cut into sorties and
  // scored by the objective with penalties (heuristics/route_score.h).
  Objective objective = Objective::makespan;
  // When given, the search stops there (checked once per CMA-ES generation) and keeps the best order seen;
  // sequence_with_cmaes shares what is left among the routes still to do, by their evaluation budgets.
  // Not recorded: a run it cuts is not reproducible.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;

  std::string invalid_reason() const;
  void record(MethodRecord& method, const std::string& prefix) const;
};

struct RouteSequence {
  std::vector<std::size_t> tasks;  // the new visiting order (the input one when nothing shorter was found)
  double length_before = 0.0;  // the route's cost: its length in the paper's model, else its mission score
  double length_after = 0.0;
  std::int64_t evaluations = 0;
  bool stopped_by_deadline = false;  // options.deadline came before the evaluation budget was spent
};

// Reorders one route (0-based task indices) under matrix m. The first run starts from the input order; the
// result is the shortest decoded order seen, accepted only when strictly shorter than the input.
// Deterministic for a given generator state.
RouteSequence sequence_route(const DistanceMatrix& m, std::span<const std::size_t> route,
                             const SequencingOptions& options, Rng& rng);

// The same search under any cost of an order (lower is better).
using OrderCost = std::function<double(std::span<const std::size_t>)>;
RouteSequence sequence_route_by(const OrderCost& cost, std::span<const std::size_t> route,
                                const SequencingOptions& options, Rng& rng);

struct SequencingResult {
  Assignment assignment;  // same tasks per vehicle, new orders
  std::vector<RouteSequence> routes;  // per vehicle
  std::int64_t evaluations = 0;
  double runtime_s = 0.0;
  std::size_t routes_stopped_by_deadline = 0;
};

// Every vehicle's route by its kind's matrix. One number is drawn from `rng` per vehicle (empty routes
// included) to seed that route's run, so routes do not depend on one another's run lengths. Throws
// std::invalid_argument for invalid options or an assignment of the wrong size.
SequencingResult sequence_with_cmaes(const Instance& instance, const TravelMatrices& travel, const Assignment& assignment,
                                     const SequencingOptions& options, Rng& rng);

// The same applied to a method's result: routes reordered, cost recomputed, "sequencing": "cmaes" and
// every option added to the method record, runtime added.
SolveResult sequence_solution(const Instance& instance, const TravelMatrices& travel, const SolveResult& result,
                              const SequencingOptions& options, Rng& rng);

}  // namespace rescueplan::heuristics
