#pragma once
// Internal to lower_bounds: the bounds on the weighted latency (sum of priority x arrival), for any size
// (docs/exact.md, "Latency bounds").

#include <vector>

#include "formulation/exact/bound_types.h"

namespace rescueplan::exact::detail {

// sum_t priority_t x the earliest arrival at t of any type able to serve it alone (a direct trip by the
// closed matrix); +infinity when some task has no such type.
double earliest_arrival_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks);

// The positional assignment bound: each task to a distinct (vehicle, position in its visiting order) slot,
// costing priority x a lower bound on the arrival at that position, solved by the Hungarian method and
// reported as its Lagrangian dual. Never below earliest_arrival_bound.
double positional_latency_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks);

}  // namespace rescueplan::exact::detail
