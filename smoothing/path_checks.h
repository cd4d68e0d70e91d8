#pragma once
// Exact, solver-free checks on a polyline: clearance from blocking discs and the discrete turning-radius
// measure the validator uses. Kept here until geometry's ObstacleField lands; the smoother asks only these.

#include <span>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::smoothing {

// The distance from c to the closed segment [a, b] (closed form: clamp the projection).
double segment_point_distance(geometry::Point a, geometry::Point b, geometry::Point c);

// The smallest (distance to centre - radius) over every segment of `path` and every disc; +infinity when
// there are no discs or fewer than two points. A path is clear when this is >= -1e-9.
double min_clearance(std::span<const geometry::Point> path, std::span<const geometry::Disc> discs);

// Per segment (from point i to i + 1) the largest fillet radius its two end turns admit (+infinity where
// neither end turns): length / (tan(theta_a / 2) + tan(theta_b / 2)). First and last points do not turn;
// repeated points are skipped, and a segment of zero length gets the radius of the segment it repeats.
std::vector<double> admissible_radii(std::span<const geometry::Point> path);

// The smallest of admissible_radii (+infinity for a straight path).
double min_admissible_radius(std::span<const geometry::Point> path);

}  // namespace rescueplan::smoothing
