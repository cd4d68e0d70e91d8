#pragma once
// Internal: seeding turning loops where a ground route doubles back at a fixed point, so that the optimiser
// starts from a drivable shape instead of a reversal it cannot undo.

#include "smoothing/waypoint_problem.h"

namespace rescueplan::smoothing::detail {

// Replaces, at each interior fixed waypoint whose turn exceeds options.loop_turn_threshold_deg, the waypoints
// around it by a teardrop loop of radius problem.curvature_radius through it. Marks the legs it touched in
// problem.loop_seeded; the reference follows the loop.
void seed_turn_loops(WaypointProblem& problem, const SmoothingInput& input, const SmoothingOptions& options);

}  // namespace rescueplan::smoothing::detail
