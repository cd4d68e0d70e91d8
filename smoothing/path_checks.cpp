#include "smoothing/path_checks.h"

#include "geometry/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rescueplan::smoothing {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();


}  // namespace

double segment_point_distance(geometry::Point a, geometry::Point b, geometry::Point c) {
  return geometry::distance_to_segment(c, a, b);
}

double DiscClearance::segment_clearance(geometry::Point a, geometry::Point b) const {
  double best = kInfinity;
  for (const geometry::Disc& d : discs_) best = std::min(best, segment_point_distance(a, b, d.center) - d.radius);
  return best;
}

double DiscClearance::path_clearance(std::span<const geometry::Point> path) const {
  double best = kInfinity;
  for (std::size_t i = 1; i < path.size(); ++i) best = std::min(best, segment_clearance(path[i - 1], path[i]));
  return best;
}

double min_clearance(std::span<const geometry::Point> path, std::span<const geometry::Disc> discs) {
  return DiscClearance(discs).path_clearance(path);
}

}  // namespace rescueplan::smoothing
