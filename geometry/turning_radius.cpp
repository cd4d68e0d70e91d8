#include "geometry/turning_radius.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rescueplan::geometry {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// tan(theta / 2) of the turn at b, from a through b to c; theta by atan2 (stable at tiny and reversed turns).
double half_turn_tangent(Point a, Point b, Point c) {
  const Point u = b - a, v = c - b;
  const double theta = std::atan2(std::abs(cross(u, v)), dot(u, v));
  return std::tan(theta / 2.0);
}

}  // namespace

std::vector<double> admissible_radii(std::span<const Point> path) {
  std::vector<double> result(path.size() < 2 ? 0 : path.size() - 1, kInfinity);
  std::vector<std::size_t> keep;  // indices of distinct consecutive points
  for (std::size_t i = 0; i < path.size(); ++i)
    if (keep.empty() || distance(path[keep.back()], path[i]) > 0.0) keep.push_back(i);
  const std::size_t n = keep.size();
  std::vector<double> need(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) need[k] = half_turn_tangent(path[keep[k - 1]], path[keep[k]], path[keep[k + 1]]);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double t = need[k] + need[k + 1];
    const double radius = t > 0.0 ? distance(path[keep[k]], path[keep[k + 1]]) / t : kInfinity;
    for (std::size_t s = keep[k]; s < keep[k + 1]; ++s) result[s] = radius;
  }
  return result;
}

double min_admissible_radius(std::span<const Point> path) {
  const std::vector<double> radii = admissible_radii(path);
  return radii.empty() ? kInfinity : *std::min_element(radii.begin(), radii.end());
}

std::vector<CurvatureSample> curvature_profile(std::span<const Point> path) {
  const std::vector<double> radii = admissible_radii(path);
  std::vector<CurvatureSample> profile;
  double along = 0.0;
  for (std::size_t s = 0; s < radii.size(); ++s) {
    const double length = distance(path[s], path[s + 1]);
    if (length > 0.0) profile.push_back({along, along + length, 1.0 / radii[s]});
    along += length;
  }
  return profile;
}

}  // namespace rescueplan::geometry
