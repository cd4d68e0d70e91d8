#pragma once
// Internal to lower_bounds: the set-partitioning LP bound, every feasible route of every type enumerated
// (the route table) and the LP solved by Ipopt through a Lagrangian dual (docs/exact.md).

#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact::detail {

// For instances small enough for the route table. `cheap` is the best cheap bound (the bisection's start
// for the makespan), `upper_bound` a known plan's value or +infinity; both only narrow the search.
double set_partitioning_bound(const Instance& instance, const TravelMatrices& travel, Objective objective, double cheap,
                              double upper_bound);

}  // namespace rescueplan::exact::detail
