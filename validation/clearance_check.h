#pragma once
// The clearance test of the validator: every segment of a path against every obstacle that blocks the
// vehicle's kind, inflated by the safety distance, by geometry's exact segment predicate (never only the
// vertices).

#include <span>
#include <vector>

#include "formulation/instance.h"

namespace rescueplan::validation {

struct ClearanceBreach {
  std::size_t segment = 0;   // from path point `segment` to `segment + 1`
  std::size_t obstacle = 0;  // index into instance.obstacles()
  double distance_to_obstacle_m = 0.0;  // from the segment to the raw (uninflated) obstacle's boundary
  double shortfall_m = 0.0;             // how far inside the safety distance
};

// Breaches deeper than `tolerance_m` (rounding of written coordinates), one per segment and obstacle.
std::vector<ClearanceBreach> clearance_breaches(const Instance& instance, VehicleKind kind,
                                                std::span<const geometry::Point> path, double tolerance_m);

}  // namespace rescueplan::validation
