#pragma once
// Internal to lower_bounds: the assignment bound on total distance (Hungarian method, docs/exact.md).

#include <vector>

#include "formulation/exact/bound_types.h"

namespace rescueplan::exact::detail {

double assignment_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks);

}  // namespace rescueplan::exact::detail
