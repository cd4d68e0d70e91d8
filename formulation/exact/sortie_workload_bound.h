#pragma once
// Internal to lower_bounds: the sortie-workload bound on the makespan, for any size (docs/exact.md,
// "Sortie workload"): for the tasks only some vehicle types can serve, the work those vehicles must do,
// counting each sortie's way home and the turnarounds of the sorties beyond one per vehicle.

#include <vector>

#include "formulation/exact/bound_types.h"

namespace rescueplan::exact::detail {

// The largest value over type subsets (all of them up to 12 types, else the whole fleet only); +infinity
// when the tasks' load needs more sorties than the types may fly.
double sortie_workload_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks);

}  // namespace rescueplan::exact::detail
