#include "smoothing/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rescueplan::smoothing {

std::string SpeedLimits::invalid_reason() const {
  if (!(cruise_speed_mps > 0.0) || !std::isfinite(cruise_speed_mps)) return "cruise_speed_mps must be positive and finite";
  if (!(longitudinal_accel_mps2 > 0.0)) return "longitudinal_accel_mps2 must be positive";
  if (!(lateral_accel_mps2 > 0.0)) return "lateral_accel_mps2 must be positive";
  return {};
}

std::vector<double> vertex_curvatures(std::span<const geometry::Point> path) {
  std::vector<double> kappa(path.size(), 0.0);
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const geometry::Point u = path[i] - path[i - 1], v = path[i + 1] - path[i];
    const double mean_length = 0.5 * (geometry::norm(u) + geometry::norm(v));
    if (geometry::norm(u) == 0.0 || geometry::norm(v) == 0.0) continue;
    kappa[i] = std::atan2(std::abs(geometry::cross(u, v)), geometry::dot(u, v)) / mean_length;
  }
  return kappa;
}

namespace {

// Time over a straight segment of length s entered at v0 and left at v1 (reachable from each other), with
// acceleration a and top speed vmax: accelerate, cruise, decelerate.
double segment_time(double s, double v0, double v1, double a, double vmax) {
  if (s <= 0.0) return 0.0;
  const double peak = std::min(vmax, std::sqrt(a * s + 0.5 * (v0 * v0 + v1 * v1)));
  const double d_acc = (peak * peak - v0 * v0) / (2.0 * a);
  const double d_dec = (peak * peak - v1 * v1) / (2.0 * a);
  const double cruise = std::max(0.0, s - d_acc - d_dec);
  return std::max(0.0, peak - v0) / a + std::max(0.0, peak - v1) / a + cruise / peak;
}

}  // namespace

SpeedProfile compute_speed_profile(std::span<const geometry::Point> path, const SpeedLimits& limits,
                                   std::span<const double> service_times_s, std::span<const double> earliest_arrivals_s) {
  if (const std::string reason = limits.invalid_reason(); !reason.empty()) throw std::invalid_argument(reason);
  if (!service_times_s.empty() && service_times_s.size() != path.size())
    throw std::invalid_argument("service_times_s must be empty or have one entry per path point");
  if (!earliest_arrivals_s.empty() && earliest_arrivals_s.size() != path.size())
    throw std::invalid_argument("earliest_arrivals_s must be empty or have one entry per path point");
  const std::size_t n = path.size();
  SpeedProfile profile;
  profile.speeds_mps.assign(n, 0.0);
  profile.times_s.assign(n, 0.0);
  if (n == 0) return profile;

  const double a = limits.longitudinal_accel_mps2;
  const std::vector<double> kappa = vertex_curvatures(path);
  std::vector<double> cap(n, limits.cruise_speed_mps);
  for (std::size_t i = 0; i < n; ++i) {
    if (kappa[i] > 0.0) cap[i] = std::min(cap[i], std::sqrt(limits.lateral_accel_mps2 / kappa[i]));
    if (!service_times_s.empty() && service_times_s[i] > 0.0) cap[i] = 0.0;
  }
  cap.front() = 0.0;
  cap.back() = 0.0;
  std::vector<double>& v = profile.speeds_mps;
  v = cap;
  for (std::size_t i = 1; i < n; ++i)  // forward: what acceleration allows
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * a * geometry::distance(path[i - 1], path[i])));
  for (std::size_t i = n - 1; i-- > 0;)  // backward: what braking allows
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * a * geometry::distance(path[i], path[i + 1])));

  for (std::size_t i = 1; i < n; ++i) {
    const double service = service_times_s.empty() ? 0.0 : std::max(0.0, service_times_s[i - 1]);
    profile.times_s[i] = profile.times_s[i - 1] + service +
                         segment_time(geometry::distance(path[i - 1], path[i]), v[i - 1], v[i], a, limits.cruise_speed_mps);
    if (!earliest_arrivals_s.empty()) profile.times_s[i] = std::max(profile.times_s[i], earliest_arrivals_s[i]);
  }
  profile.duration_s = profile.times_s.back();
  return profile;
}

}  // namespace rescueplan::smoothing
