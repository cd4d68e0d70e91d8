#pragma once

// One run of OMPL's Informed-RRT* between two points (rrt_legs.h plans, caches and post-processes the legs).
// The only code that includes OMPL: the solver part rescueplan-rrt.so (core/solver_module.h).

#include "geometry/obstacle_field.h"
#include "paths/rrt_legs.h"

namespace rescueplan::paths {

// From a to b inside `box`, around `field`, under options' budget (iterations, else time), seeded by
// report.leg_seed. Sets report.iterations and report.status (solved or timeout, with report.reason) and
// returns RRT*'s own path, empty when it found none.
geometry::Polyline informed_rrt_star(const geometry::ObstacleField& field, const geometry::Box& box, geometry::Point a,
                                     geometry::Point b, const RrtOptions& options, LegReport& report);

}  // namespace rescueplan::paths
