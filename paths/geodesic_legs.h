#pragma once
// Geodesic legs (the default paths): the exact shortest path per vehicle kind between consecutive stops,
// written as a clearance-safe polyline (geometry's circumscribed-polygon sampling), from the kind's
// profile (formulation/geometry_profiles.h).

#include <memory>

#include "formulation/geometry_profiles.h"
#include "formulation/instance.h"
#include "formulation/leg_paths.h"

namespace rescueplan::paths {

// Straight lines for instances with fixed distances (benchmark files, no obstacles). Keeps references to
// `instance` and `profiles`, which must outlive the legs.
std::unique_ptr<LegPaths> geodesic_legs(const Instance& instance, const GeometryProfiles& profiles);
// The same with profiles of its own (built here).
std::unique_ptr<LegPaths> geodesic_legs(const Instance& instance);

}  // namespace rescueplan::paths
