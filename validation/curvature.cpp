#include "validation/curvature.h"

#include <cmath>
#include <limits>

namespace rescueplan::validation {
namespace {

// tan(theta / 2) of the turn at b, from a through b to c, by atan2 (stable for tiny and near-reversal turns).
double half_turn_tangent(geometry::Point a, geometry::Point b, geometry::Point c) {
  const geometry::Point u = b - a, v = c - b;
  const double theta = std::atan2(std::abs(geometry::cross(u, v)), geometry::dot(u, v));
  return std::tan(theta / 2.0);
}

}  // namespace

std::vector<TightSegment> admissible_radii(std::span<const geometry::Point> path) {
  // Indices of the points that matter: drop repeated points.
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < path.size(); ++i)
    if (keep.empty() || geometry::distance(path[keep.back()], path[i]) > 0.0) keep.push_back(i);

  const std::size_t n = keep.size();
  std::vector<double> need(n, 0.0);  // tan(theta/2) at each kept point; ends do not turn
  for (std::size_t k = 1; k + 1 < n; ++k) need[k] = half_turn_tangent(path[keep[k - 1]], path[keep[k]], path[keep[k + 1]]);

  std::vector<TightSegment> result;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double length = geometry::distance(path[keep[k]], path[keep[k + 1]]);
    const double t = need[k] + need[k + 1];
    const double radius = t > 0.0 ? length / t : std::numeric_limits<double>::infinity();
    result.push_back({keep[k], radius});
  }
  return result;
}

}  // namespace rescueplan::validation
