#pragma once
// A time-optimal speed profile along a polyline under a cruise speed, a longitudinal acceleration limit and a
// lateral one (v <= sqrt(a_lat / kappa) at each vertex), by a forward and a backward pass.

#include <span>
#include <string>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::smoothing {

struct SpeedLimits {
  double cruise_speed_mps = 10.0;         // > 0
  double longitudinal_accel_mps2 = 2.0;   // > 0
  double lateral_accel_mps2 = 2.0;        // > 0
  // Empty, or why the limits are unusable.
  std::string invalid_reason() const;
};

struct SpeedProfile {
  std::vector<double> speeds_mps;   // one per path point
  std::vector<double> times_s;      // one per path point, starting at 0
  double duration_s = 0.0;          // the last time
};

// The discrete curvature at each vertex: turning angle (atan2) over the mean of the two adjacent segment
// lengths; 0 at the ends and where a neighbour coincides.
std::vector<double> vertex_curvatures(std::span<const geometry::Point> path);

// `service_times_s` is empty or one per point: a vehicle stops at a point with a positive service time and
// spends it there before leaving. The vehicle starts and ends at rest. `earliest_arrivals_s` is empty or one
// per point: a point is not reached before that time (a task's release); an early vehicle spends the
// difference on the segment into it, as if it waited just short of it. Throws std::invalid_argument on bad
// limits or a list of the wrong size.
SpeedProfile compute_speed_profile(std::span<const geometry::Point> path, const SpeedLimits& limits,
                                   std::span<const double> service_times_s = {},
                                   std::span<const double> earliest_arrivals_s = {});

}  // namespace rescueplan::smoothing
