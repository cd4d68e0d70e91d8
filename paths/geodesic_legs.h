#pragma once
// Geodesic legs (the default paths): the exact shortest path per vehicle kind between consecutive stops,
// written as a clearance-safe polyline (geometry's circumscribed-polygon sampling). Built once per instance.

#include <memory>

#include "formulation/instance.h"
#include "formulation/leg_paths.h"

namespace rescueplan::paths {

// Straight lines for instances with fixed distances (benchmark files, no obstacles).
std::unique_ptr<LegPaths> geodesic_legs(const Instance& instance);

}  // namespace rescueplan::paths
