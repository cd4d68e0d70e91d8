#pragma once
// Internal to lower_bounds: the distinct-vehicles bound on the makespan (docs/exact.md).

#include <vector>

#include "formulation/exact/bound_types.h"

namespace rescueplan::exact::detail {

// Never below `floor` (the round-trip bound the caller computed).
double distinct_vehicles_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks, double floor);

}  // namespace rescueplan::exact::detail
