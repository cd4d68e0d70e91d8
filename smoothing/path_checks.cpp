#include "smoothing/path_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rescueplan::smoothing {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// tan(theta / 2) of the turn at b, from a through b to c; theta by atan2 (stable at tiny and reversed turns).
double half_turn_tangent(geometry::Point a, geometry::Point b, geometry::Point c) {
  const geometry::Point u = b - a, v = c - b;
  const double theta = std::atan2(std::abs(geometry::cross(u, v)), geometry::dot(u, v));
  return std::tan(theta / 2.0);
}

}  // namespace

double segment_point_distance(geometry::Point a, geometry::Point b, geometry::Point c) {
  const geometry::Point ab = b - a;
  const double len2 = geometry::dot(ab, ab);
  if (len2 == 0.0) return geometry::distance(a, c);
  const double t = std::clamp(geometry::dot(c - a, ab) / len2, 0.0, 1.0);
  return geometry::distance(a + t * ab, c);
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

std::vector<double> admissible_radii(std::span<const geometry::Point> path) {
  std::vector<double> result(path.size() < 2 ? 0 : path.size() - 1, kInfinity);
  std::vector<std::size_t> keep;  // indices of distinct consecutive points
  for (std::size_t i = 0; i < path.size(); ++i)
    if (keep.empty() || geometry::distance(path[keep.back()], path[i]) > 0.0) keep.push_back(i);
  const std::size_t n = keep.size();
  std::vector<double> need(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) need[k] = half_turn_tangent(path[keep[k - 1]], path[keep[k]], path[keep[k + 1]]);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double t = need[k] + need[k + 1];
    const double radius = t > 0.0 ? geometry::distance(path[keep[k]], path[keep[k + 1]]) / t : kInfinity;
    for (std::size_t s = keep[k]; s < keep[k + 1]; ++s) result[s] = radius;
  }
  return result;
}

double min_admissible_radius(std::span<const geometry::Point> path) {
  const std::vector<double> radii = admissible_radii(path);
  return radii.empty() ? kInfinity : *std::min_element(radii.begin(), radii.end());
}

}  // namespace rescueplan::smoothing
