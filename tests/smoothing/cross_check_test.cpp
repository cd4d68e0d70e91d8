#include "smoothing/ipopt_cross_check.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rescueplan::smoothing {
namespace {

void expect_agreement(const CrossCheckResult& r) {
  EXPECT_TRUE(r.ipopt_converged) << r.BriefReport();
  EXPECT_NEAR(r.ipopt_objective, r.ceres_objective, 1e-4 * std::abs(r.ceres_objective)) << r.BriefReport();
  EXPECT_LE(r.max_waypoint_difference_m, 1e-3) << r.BriefReport();
}

TEST(CrossCheck, AgreesWhereConstraintsAreInactive) {
  // A zig-zag with no discs and no turning limit: a convex quadratic both solvers must solve alike.
  SmoothingInput input;
  input.path = {{0, 0}, {20, 10}, {40, -10}, {60, 10}, {80, 0}};
  input.fixed_indices = {0, 2, 4};
  expect_agreement(cross_check_with_ipopt(input, SmoothingOptions{}));
}

TEST(CrossCheck, AgreesWithActiveClearance) {
  // A detour over a disc that the length term pulls the path onto: clearance is active at the optimum.
  SmoothingInput input;
  input.path = {{0, 0}, {20, 6}, {40, 0}};
  input.fixed_indices = {0, 2};
  input.blocking_discs = {{{20, 0}, 3.0}};
  input.clearance_margin_m = 0.5;
  SmoothingOptions options;
  options.spacing_m = 4.0;
  options.violation_tolerance_m = 1e-7;
  options.max_continuation_rounds = 14;
  expect_agreement(cross_check_with_ipopt(input, options));
}

TEST(CrossCheck, AgreesWithActiveCurvature) {
  // A right-angle corner with 30 m legs and a 40 m turning radius: curvature is active at the optimum.
  SmoothingInput input;
  input.path = {{0, 0}, {30, 0}, {30, 30}};
  input.fixed_indices = {0, 2};
  input.min_turn_radius_m = 40.0;
  SmoothingOptions options;
  options.violation_tolerance_m = 1e-6;
  options.max_continuation_rounds = 16;
  expect_agreement(cross_check_with_ipopt(input, options));
}

}  // namespace
}  // namespace rescueplan::smoothing
