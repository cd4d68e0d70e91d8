#include "smoothing/smoother.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <gtest/gtest.h>

#include "geometry/clearance.h"
#include "geometry/obstacle_field.h"

namespace rescueplan::smoothing {
namespace {

using geometry::Disc;
using geometry::Point;

// Base at the origin, one task at (110, 0), back to base, with a detour around a disc on the way out
// written as the geodesic planner does (vertices outside the inflated disc).
SmoothingInput detour_route() {
  SmoothingInput input;
  input.path = {{0, 0}, {40, 0}, {47, 10}, {63, 10}, {70, 0}, {110, 0}, {60, 40}, {0, 0}};
  input.fixed_indices = {0, 5, 7};
  input.blocking_discs = {{{55, 0}, 8.0}, {{30, 30}, 5.0}};
  input.clearance_margin_m = 0.5;
  return input;
}

void expect_fixed_points_exact(const SmoothingInput& input, const SmoothingResult& result) {
  ASSERT_EQ(result.fixed_indices.size(), input.fixed_indices.size());
  for (std::size_t k = 0; k < input.fixed_indices.size(); ++k) {
    const Point want = input.path[input.fixed_indices[k]];
    const Point got = result.path[result.fixed_indices[k]];
    EXPECT_EQ(got.x, want.x);
    EXPECT_EQ(got.y, want.y);
  }
}

TEST(Smoother, FixedPointsStayExactlyFixedAndPathIsClear) {
  const SmoothingInput input = detour_route();
  ASSERT_GE(geometry::ObstacleField(input.blocking_discs).clearance(input.path), 0.0);
  const SmoothingResult result = smooth_path(input, SmoothingOptions{});
  expect_fixed_points_exact(input, result);
  for (std::size_t i = 1; i < result.path.size(); ++i)
    for (const Disc& d : input.blocking_discs)
      EXPECT_GE(geometry::distance_to_segment(d.center, result.path[i - 1], result.path[i]), d.radius - 1e-9);
  for (const LegReport& leg : result.legs) EXPECT_EQ(leg.status, LegStatus::kSmoothed);
  EXPECT_LT(result.objective_final, result.objective_initial);
  EXPECT_GT(result.path.size(), input.path.size());
  EXPECT_FALSE(result.BriefReport().empty());
}

// Past its deadline no Ceres round runs and the result says so; before it, the result is as without one.
TEST(Smoother, ADeadlinePassedStopsTheOptimisationAndSaysSo) {
  const SmoothingInput input = detour_route();
  SmoothingOptions late;
  late.deadline = std::chrono::steady_clock::now();
  const SmoothingResult stopped = smooth_path(input, late);
  EXPECT_TRUE(stopped.stopped_by_deadline);
  EXPECT_EQ(stopped.iterations, 0);
  SmoothingOptions early;
  early.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  const SmoothingResult timed = smooth_path(input, early);
  const SmoothingResult free = smooth_path(input, SmoothingOptions{});
  EXPECT_FALSE(timed.stopped_by_deadline);
  EXPECT_EQ(timed.path, free.path);
  EXPECT_EQ(timed.iterations, free.iterations);
}

TEST(Smoother, SharpCornerMeetsTurningRadius) {
  SmoothingInput input;
  // A 143 degree turn: tan(71.6 deg) = 3, so the input admits only 100 / 3 = 33 m.
  input.path = {{0, 0}, {100, 0}, {20, 60}};
  input.fixed_indices = {0, 2};
  input.min_turn_radius_m = 40.0;
  const SmoothingResult result = smooth_path(input, SmoothingOptions{});
  EXPECT_LT(result.min_radius_before_m, 34.0);
  EXPECT_GE(result.min_radius_after_m, 40.0) << result.BriefReport();
  EXPECT_TRUE(result.curvature_met);
  EXPECT_EQ(result.legs[0].status, LegStatus::kSmoothed);
  expect_fixed_points_exact(input, result);
}

TEST(Smoother, SharpCornerAtTaskMeetsTurningRadius) {
  // The corner is a task: the path must still pass exactly through it, turning no tighter than 15 m.
  SmoothingInput input;
  input.path = {{0, 0}, {100, 0}, {100, 100}};
  input.fixed_indices = {0, 1, 2};
  input.min_turn_radius_m = 15.0;
  input.blocking_discs = {{{60, 40}, 6.0}};
  const SmoothingResult result = smooth_path(input, SmoothingOptions{});
  EXPECT_GE(result.min_radius_after_m, 15.0) << result.BriefReport();
  EXPECT_TRUE(result.curvature_met);
  EXPECT_GE(result.min_clearance_after_m, -1e-9);
  expect_fixed_points_exact(input, result);
}

TEST(Smoother, LegThatCannotBeSmoothedSafelyKeepsItsInputPath) {
  // Penalties too weak to matter, one round: the optimum cuts into the disc, so the check must give the
  // input leg back, while the other leg (no disc near it) is smoothed.
  SmoothingInput input = detour_route();
  SmoothingOptions options;
  options.initial_penalty_weight = 1e-9;
  options.max_continuation_rounds = 1;
  options.reference_weight = 0.0;
  const SmoothingResult result = smooth_path(input, options);
  EXPECT_EQ(result.legs[0].status, LegStatus::kKeptUnsafe);
  EXPECT_GE(result.min_clearance_after_m, -1e-9);
  expect_fixed_points_exact(input, result);
  // The kept leg is the input's, point for point.
  for (std::size_t i = 0; i <= 5; ++i) EXPECT_EQ(result.path[i], input.path[i]);
}

TEST(Smoother, SpeedProfileTimesWithService) {
  SmoothingInput input = detour_route();
  input.speed = SpeedLimits{10.0, 1.0, 2.0};
  input.service_times_s = {0.0, 120.0, 0.0};
  const SmoothingResult result = smooth_path(input, SmoothingOptions{});
  ASSERT_EQ(result.times_s.size(), result.path.size());
  EXPECT_EQ(result.times_s.front(), 0.0);
  EXPECT_DOUBLE_EQ(result.duration_s, result.times_s.back());
  EXPECT_GT(result.duration_s, 120.0 + result.length_after_m / 10.0);
}

TEST(Smoother, DeterministicToTheByte) {
  SmoothingInput input = detour_route();
  input.min_turn_radius_m = 10.0;
  const SmoothingResult a = smooth_path(input, SmoothingOptions{});
  const SmoothingResult b = smooth_path(input, SmoothingOptions{});
  ASSERT_EQ(a.path.size(), b.path.size());
  EXPECT_EQ(std::memcmp(a.path.data(), b.path.data(), a.path.size() * sizeof(Point)), 0);
  EXPECT_EQ(a.BriefReport(), b.BriefReport());
}

TEST(Smoother, RejectsInvalidInputAndOptions) {
  SmoothingInput input = detour_route();
  input.fixed_indices = {0, 4};
  EXPECT_THROW(smooth_path(input, SmoothingOptions{}), std::invalid_argument);
  SmoothingOptions options;
  options.spacing_m = 0.0;
  EXPECT_FALSE(options.invalid_reason().empty());
  EXPECT_THROW(smooth_path(detour_route(), options), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan::smoothing

namespace rescueplan::smoothing {
namespace {

TEST(Smoother, DoubledBackTaskGetsTurningLoop) {
  // Out to a task and straight back the same way: a reversal no ground vehicle with a 10 m turning radius
  // can drive. The seeded teardrop loop passes through the task and keeps the radius.
  SmoothingInput input;
  input.path = {{0, 0}, {100, 0}, {0, 0}};
  input.fixed_indices = {0, 1, 2};
  input.min_turn_radius_m = 10.0;
  const SmoothingResult result = smooth_path(input, SmoothingOptions{});
  EXPECT_TRUE(result.legs[0].loop_seeded);
  EXPECT_TRUE(result.legs[1].loop_seeded);
  EXPECT_GE(result.min_radius_after_m, 10.0) << result.BriefReport();
  EXPECT_TRUE(result.curvature_met);
  expect_fixed_points_exact(input, result);
}

TEST(Smoother, DoubledBackTaskLoopIsPushedOffADisc) {
  // The disc at (90, 12) sits on the seeded loop: the optimiser must move the loop off it and keep the radius.
  SmoothingInput input;
  input.path = {{0, 0}, {100, 0}, {0, 0}};
  input.fixed_indices = {0, 1, 2};
  input.min_turn_radius_m = 10.0;
  input.blocking_discs = {{{90, 12}, 2.5}, {{50, -6}, 3.0}};
  const SmoothingResult result = smooth_path(input, SmoothingOptions{});
  EXPECT_GE(result.min_clearance_after_m, -1e-9) << result.BriefReport();
  EXPECT_GE(result.min_radius_after_m, 10.0) << result.BriefReport();
  for (const LegReport& leg : result.legs) EXPECT_EQ(leg.status, LegStatus::kSmoothed);
  expect_fixed_points_exact(input, result);
}

}  // namespace
}  // namespace rescueplan::smoothing

namespace rescueplan::smoothing {
namespace {

TEST(Smoother, LengthLimitGivesBackTheLegsThatGrew) {
  // The turning loop makes the route longer than 205 m: both legs get their input back.
  SmoothingInput input;
  input.path = {{0, 0}, {100, 0}, {0, 0}};
  input.fixed_indices = {0, 1, 2};
  input.min_turn_radius_m = 10.0;
  input.max_length_m = 205.0;
  const SmoothingResult result = smooth_path(input, SmoothingOptions{});
  for (const LegReport& leg : result.legs) EXPECT_EQ(leg.status, LegStatus::kKeptLength);
  EXPECT_EQ(result.path, input.path);
  EXPECT_TRUE(result.length_within_limit);
  EXPECT_FALSE(result.curvature_met);
}

TEST(Smoother, RepeatedPointsDoNotBreakTheSolve) {
  SmoothingInput input;
  input.path = {{0, 0}, {50, 0}, {50, 0}, {80, 30}, {80, 30}, {120, 30}};
  input.fixed_indices = {0, 4, 5};
  input.min_turn_radius_m = 8.0;
  const SmoothingResult result = smooth_path(input, SmoothingOptions{});
  for (const Point& p : result.path) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
  EXPECT_GE(result.min_radius_after_m, 8.0) << result.BriefReport();
  expect_fixed_points_exact(input, result);
}

}  // namespace
}  // namespace rescueplan::smoothing
