#pragma once
// Valid lower bounds on the optimum of the allocation problem, for any size, each with its name; the best
// is the largest. Which bound is computed when, and why each is valid: docs/exact.md.

#include <chrono>
#include <cstddef>
#include <optional>
#include <limits>
#include <string>
#include <vector>

#include "formulation/objective.h"
#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

struct LowerBound {
  double value = 0.0;  // seconds (makespan, latency) or metres (distance); +infinity proves infeasibility
  std::string name;
};

struct LowerBoundOptions {
  Objective objective = Objective::makespan;
  // Up to this many tasks every feasible route is enumerated and the set-partitioning LP is solved by Ipopt.
  std::size_t max_enumerated_tasks = 16;
  // A known feasible objective value (a heuristic's or the optimum), or +infinity: only narrows the makespan
  // bisection; the bound stays valid whatever is passed.
  double upper_bound = std::numeric_limits<double>::infinity();
  // > 0: also the column-generation bound (makespan, distance and latency, any size) within this many seconds; its
  // value is then whatever was proven by the limit, so two runs may differ when the limit cuts one.
  double column_generation_time_limit_s = 0.0;
  // When given, no bound starts after this point in time (the shortest-path closure they all need is checked
  // as it goes, the column-generation bound gets at most the time left): the report holds the bounds
  // finished by then, each valid, and none at all when the closure did not finish.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;

  std::string invalid_reason() const;  // empty when valid
};

struct LowerBoundReport {
  std::vector<LowerBound> bounds;  // every bound computed, in the order computed
  LowerBound best;                 // the largest of them; value NaN when options.deadline left none
  bool stopped_by_deadline = false;  // some bound was left out for options.deadline
};

// For any size: round-trip, workload, distinct-vehicles and sortie workload (makespan), cheapest-entry,
// assignment and the walk relaxation (distance), or earliest arrival and positional assignment (latency);
// up to options.max_enumerated_tasks tasks also the set-partitioning LP bound by Ipopt (makespan and
// distance), and when asked the column-generation bound (column_generation.h). Valid with sorties, turnarounds and deadlines (which only constrain the optimum further).
// docs/exact.md says why each is valid.
LowerBoundReport lower_bounds(const Instance& instance, const TravelMatrices& travel, const LowerBoundOptions& options);

}  // namespace rescueplan::exact
