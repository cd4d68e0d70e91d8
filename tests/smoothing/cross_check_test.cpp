#include "smoothing/ipopt_cross_check.h"

#include <cmath>
#include <stdexcept>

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

// A ground leg as the planner writes them for a UGV with a 25 m turning radius: out to a task and straight
// back (the smoother seeds a turning loop there), passing 0.2 m from a disc both ways, so clearance and
// curvature are both active. The quasi-Newton Ipopt took minutes on such legs and then failed; with the
// exact Hessian and the penalty's multipliers as its start it must converge, and agree with Ceres to what
// the penalty's violation tolerance (1 mm) allows.
SmoothingInput turning_ground_leg() {
  SmoothingInput input;
  input.path = {{0, 0}, {400, 0}, {0, 0}};
  input.fixed_indices = {0, 1, 2};
  input.min_turn_radius_m = 25.0;
  input.blocking_discs = {{{200, -5.2}, 5.0}};
  input.clearance_margin_m = 0.5;
  return input;
}

TEST(CrossCheck, ConvergesOnATurningRadiusGroundLegWithTheExactHessian) {
  const CrossCheckResult r = cross_check_with_ipopt(turning_ground_leg(), SmoothingOptions{});
  EXPECT_GT(r.constraints, 100) << r.BriefReport();
  EXPECT_TRUE(r.ipopt_converged) << r.BriefReport();
  EXPECT_LE(r.ipopt_max_constraint_violation_m, 1e-6) << r.BriefReport();
  EXPECT_NEAR(r.ipopt_objective, r.ceres_objective, 1e-4 * std::abs(r.ceres_objective)) << r.BriefReport();
  EXPECT_LE(r.max_waypoint_difference_m, 0.05) << r.BriefReport();
}

TEST(CrossCheck, ExactAndQuasiNewtonHessiansAgreeOnASmallProblem) {
  SmoothingInput input;
  input.path = {{0, 0}, {30, 0}, {30, 30}};
  input.fixed_indices = {0, 2};
  input.min_turn_radius_m = 40.0;
  CrossCheckOptions quasi_newton;
  quasi_newton.exact_hessian = false;
  const CrossCheckResult exact = cross_check_with_ipopt(input, SmoothingOptions{});
  const CrossCheckResult lbfgs = cross_check_with_ipopt(input, SmoothingOptions{}, quasi_newton);
  ASSERT_TRUE(exact.ipopt_converged) << exact.BriefReport();
  ASSERT_TRUE(lbfgs.ipopt_converged) << lbfgs.BriefReport();
  EXPECT_NEAR(exact.ipopt_objective, lbfgs.ipopt_objective, 1e-6 * std::abs(exact.ipopt_objective));
}

TEST(CrossCheck, RefusesInvalidOptions) {
  CrossCheckOptions bad;
  bad.max_iterations = 0;
  EXPECT_FALSE(bad.invalid_reason().empty());
  EXPECT_THROW(cross_check_with_ipopt(turning_ground_leg(), SmoothingOptions{}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan::smoothing
