#pragma once
// Exact, solver-free checks on a polyline: clearance from blocking discs and the discrete turning-radius
// measure the validator uses. Kept here until geometry's ObstacleField lands; the smoother asks only these.

#include <span>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::smoothing {

// The distance from c to the closed segment [a, b] (closed form: clamp the projection).
double segment_point_distance(geometry::Point a, geometry::Point b, geometry::Point c);

// The one question the smoother asks about obstacles, asked one way (STYLE 11); geometry's ObstacleField
// is to take its place. Holds a copy of the blocking (already inflated) discs.
class DiscClearance {
 public:
  explicit DiscClearance(std::span<const geometry::Disc> discs) : discs_(discs.begin(), discs.end()) {}
  // min over discs of (segment-to-centre distance - radius); +infinity without discs.
  double segment_clearance(geometry::Point a, geometry::Point b) const;
  // Clear: segment-to-centre distance >= radius - 1e-9 for every disc.
  bool is_segment_clear(geometry::Point a, geometry::Point b) const { return segment_clearance(a, b) >= -kTolerance; }
  // The smallest segment clearance of a polyline (+infinity for fewer than two points).
  double path_clearance(std::span<const geometry::Point> path) const;
  bool is_path_clear(std::span<const geometry::Point> path) const { return path_clearance(path) >= -kTolerance; }

  static constexpr double kTolerance = 1e-9;

 private:
  std::vector<geometry::Disc> discs_;
};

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
