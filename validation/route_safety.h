#pragma once
// The guard of a stage that replaces a route's path (smoothing): is the new route less safe than the old?

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "validation/validate.h"

namespace rescueplan::validation {

// The codes that concern the safety or feasibility of a path itself: clearance, range-exceeded,
// out-of-bounds, task-not-on-path, path-not-at-base, curvature, times-invalid.
bool is_path_safety_code(ViolationCode code);

// Whether `after` has more violations of some path-safety code than `before`, by validate_route on each
// (so the cost is that of the two routes, not of the plan they belong to).
bool less_safe(const Instance& instance, const Route& before, const Route& after, const ValidationOptions& options = {});

}  // namespace rescueplan::validation
