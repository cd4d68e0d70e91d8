#pragma once
// Solver-free checks on a polyline: clearance from blocking discs (closed form, with the 1e-9 m tolerance the
// smoother's exact end check uses) and the discrete turning-radius measure the validator uses.

#include <span>
#include <vector>

#include "geometry/point.h"
#include "geometry/turning_radius.h"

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

// The validator's turning-radius measure, defined once in geometry.
using geometry::admissible_radii;
using geometry::min_admissible_radius;

}  // namespace rescueplan::smoothing
