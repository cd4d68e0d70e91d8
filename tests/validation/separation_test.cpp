#include <gtest/gtest.h>

#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "validation/separation.h"
#include "validation/validate.h"

namespace rescueplan::validation {
namespace {

TimedPath line(geometry::Point a, geometry::Point b, double t0, double t1) { return {{a, b}, {t0, t1}}; }

TEST(Separation, CrossingPathsAtTheSameMomentAreFoundAtTheirClosestApproach) {
  // A goes east along y = 0, B north along x = 1000; both reach (1000, 0) at t = 100.
  const TimedPath a = line({0, 0}, {2000, 0}, 0, 200);
  const TimedPath b = line({1000, -1000}, {1000, 1000}, 0, 200);
  const auto found = close_approaches(a, b, {-5000, -5000}, 10, 50);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].time_s, 100.0, 1e-9);
  EXPECT_NEAR(found[0].distance_m, 0.0, 1e-9);
}

TEST(Separation, SamePlaceAtDifferentTimesIsNoConflict) {
  const TimedPath a = line({0, 0}, {2000, 0}, 0, 200);
  const TimedPath b = line({1000, -1000}, {1000, 1000}, 150, 350);  // at (1000, 0) at t = 250, A long gone
  EXPECT_TRUE(close_approaches(a, b, {-5000, -5000}, 10, 50).empty());
}

TEST(Separation, NearTheBaseIsSkipped) {
  const TimedPath a = line({0, 0}, {0, 100}, 0, 10);
  const TimedPath b = line({0, 0}, {10, 100}, 0, 10);
  EXPECT_TRUE(close_approaches(a, b, {0, 0}, 500, 50).empty());
}

TEST(Separation, TwoAircraftOnOneRouteAreWarnedNotViolated) {
  const Instance instance = read_scenario("tests/data/validation/Scenario.json");
  Plan plan = read_plan("tests/data/validation/Valid.json");
  Route copy = plan.routes[0];
  ASSERT_EQ(copy.vehicle, "uav-1");
  copy.vehicle = "uav-2";
  copy.tasks.clear();  // it flies along without serving: the tasks stay served once
  plan.routes.push_back(copy);
  plan.summary.total_distance_m += copy.distance_m;
  plan.summary.energy_j += copy.distance_m;
  plan.routes.back().duration_s = copy.distance_m / 16.6667;
  const ValidationReport r = validate_plan(instance, plan);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_TRUE(has_code(r.warnings[0], ViolationCode::separation));
  for (const Violation& v : r.violations) EXPECT_FALSE(has_code(v, ViolationCode::separation));
}

}  // namespace
}  // namespace rescueplan::validation
