#include "smoothing/speed_profile.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace rescueplan::smoothing {
namespace {

using geometry::Point;

TEST(SpeedProfile, RespectsCruiseAccelerationAndLateralLimits) {
  std::vector<Point> path;
  for (int k = 0; k <= 40; ++k) path.push_back({5.0 * k, 0.0});
  for (int k = 1; k <= 10; ++k) {  // a quarter circle of radius 20 m
    const double a = M_PI / 2.0 * k / 10.0;
    path.push_back({200.0 + 20.0 * std::sin(a), 20.0 - 20.0 * std::cos(a)});
  }
  for (int k = 1; k <= 20; ++k) path.push_back({220.0, 20.0 + 5.0 * k});
  const SpeedLimits limits{15.0, 1.5, 2.0};
  std::vector<double> service(path.size(), 0.0);
  service[20] = 30.0;  // a stop in the middle of the first straight
  const SpeedProfile profile = compute_speed_profile(path, limits, service);
  const std::vector<double> kappa = vertex_curvatures(path);
  ASSERT_EQ(profile.speeds_mps.size(), path.size());
  EXPECT_EQ(profile.speeds_mps.front(), 0.0);
  EXPECT_EQ(profile.speeds_mps.back(), 0.0);
  EXPECT_EQ(profile.speeds_mps[20], 0.0);
  EXPECT_EQ(profile.times_s.front(), 0.0);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double v = profile.speeds_mps[i];
    EXPECT_LE(v, limits.cruise_speed_mps + 1e-12);
    if (kappa[i] > 0.0) {
      EXPECT_LE(v * v * kappa[i], limits.lateral_accel_mps2 * (1.0 + 1e-9));
    }
    if (i > 0) {
      const double s = geometry::distance(path[i - 1], path[i]);
      const double dv2 = std::abs(v * v - profile.speeds_mps[i - 1] * profile.speeds_mps[i - 1]);
      EXPECT_LE(dv2, 2.0 * limits.longitudinal_accel_mps2 * s * (1.0 + 1e-9));
      EXPECT_GT(profile.times_s[i], profile.times_s[i - 1]);
      // No segment is crossed faster than at cruise speed.
      const double service_here = i - 1 == 20 ? 30.0 : 0.0;
      EXPECT_GE(profile.times_s[i] - profile.times_s[i - 1] - service_here, s / limits.cruise_speed_mps - 1e-9);
    }
  }
  EXPECT_DOUBLE_EQ(profile.duration_s, profile.times_s.back());
  EXPECT_GT(profile.times_s[21] - profile.times_s[20], 30.0);
}

TEST(SpeedProfile, StraightLineTimeIsTrapezoid) {
  // 1000 m, cruise 10, a = 1: 10 s up (50 m), 900 m at 10 m/s, 10 s down.
  const std::vector<Point> path = {{0, 0}, {1000, 0}};
  const SpeedProfile profile = compute_speed_profile(path, {10.0, 1.0, 1.0});
  EXPECT_NEAR(profile.duration_s, 110.0, 1e-9);
}

// A point released later than the vehicle could reach it is reached at its release; the time after it
// moves on by the same wait, and the rest of the path keeps its segment times.
TEST(SpeedProfile, AnEarlyVehicleReachesAPointAtItsEarliestArrival) {
  const std::vector<Point> path = {{0, 0}, {1000, 0}, {2000, 0}};
  const std::vector<double> service = {0.0, 5.0, 0.0};
  const SpeedProfile free = compute_speed_profile(path, {10.0, 1.0, 1.0}, service);
  const std::vector<double> earliest = {0.0, free.times_s[1] + 40.0, 0.0};
  const SpeedProfile held = compute_speed_profile(path, {10.0, 1.0, 1.0}, service, earliest);
  EXPECT_DOUBLE_EQ(held.times_s[1], earliest[1]);
  EXPECT_NEAR(held.times_s[2] - held.times_s[1], free.times_s[2] - free.times_s[1], 1e-9);
  // Already late for it, nothing changes.
  const std::vector<double> past = {0.0, free.times_s[1] - 1.0, 0.0};
  EXPECT_EQ(compute_speed_profile(path, {10.0, 1.0, 1.0}, service, past).times_s, free.times_s);
  EXPECT_THROW(compute_speed_profile(path, {10.0, 1.0, 1.0}, service, std::vector<double>{0.0}), std::invalid_argument);
}

TEST(SpeedProfile, RejectsBadLimits) {
  const std::vector<Point> path = {{0, 0}, {1, 0}};
  EXPECT_FALSE((SpeedLimits{0.0, 1.0, 1.0}).invalid_reason().empty());
  EXPECT_THROW(compute_speed_profile(path, {10.0, -1.0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan::smoothing
