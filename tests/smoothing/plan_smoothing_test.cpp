#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>

#include "formulation/evaluate.h"
#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "smoothing/plan_smoothing.h"

namespace rescueplan::smoothing {
namespace {

// Routes are smoothed in parallel: the plan must not depend on how many threads did it, nor on which
// finished first.
TEST(PlanSmoothing, ThePlanIsTheSameOnOneThreadAndOnSeveral) {
  const Instance instance = read_scenario("tests/data/validation/Scenario.json");
  Plan plan = read_plan("tests/data/validation/Valid.json");
  for (int copy = 0; copy < 3; ++copy) plan.routes.push_back(plan.routes[copy % 2]);  // more routes than threads
  PlanSmoothingOptions one, four;
  one.threads = 1;
  four.threads = 4;
  const std::string serial = plan_to_json(smooth_plan(instance, plan, one).plan);
  EXPECT_EQ(plan_to_json(smooth_plan(instance, plan, four).plan), serial);
  EXPECT_NE(plan_to_json(plan), serial);  // smoothing did change the paths
}

// The speed profile reaches a task no earlier than its release (the evaluator reads a timed route's
// arrivals from its times), and what follows moves on from there.
TEST(PlanSmoothing, ASmoothedRouteReachesATaskNoEarlierThanItsRelease) {
  Instance::Data d = read_scenario("tests/data/validation/Scenario.json").data();
  const Plan plan = read_plan("tests/data/validation/Valid.json");
  const Instance free(d);
  const Plan smoothed_free = smooth_plan(free, plan, {}).plan;
  const RouteMetrics before = evaluate_route(free, smoothed_free.routes[1]);  // ugv-1: T3, T2
  ASSERT_EQ(before.arrivals_s.size(), 2u);
  d.tasks[*free.task_index("T2")].release_s = before.arrivals_s[1] + 100.0;
  const Instance released(d);
  const Plan smoothed = smooth_plan(released, plan, {}).plan;
  const RouteMetrics after = evaluate_route(released, smoothed.routes[1]);
  ASSERT_EQ(after.arrivals_s.size(), 2u);
  EXPECT_DOUBLE_EQ(after.arrivals_s[0], before.arrivals_s[0]);
  EXPECT_NEAR(after.arrivals_s[1], before.arrivals_s[1] + 100.0, 1e-6);
  EXPECT_NEAR(after.duration_s, before.duration_s + 100.0, 1e-6);
}

TEST(PlanSmoothing, OfSeveralBadRoutesTheFirstInPlanOrderIsReported) {
  const Instance instance = read_scenario("tests/data/validation/Scenario.json");
  Plan plan = read_plan("tests/data/validation/Valid.json");
  plan.routes[0].tasks = {"T9"};  // no such task
  plan.routes[1].tasks = {"T8"};
  PlanSmoothingOptions options;
  options.threads = 2;
  for (int run = 0; run < 5; ++run) {
    try {
      smooth_plan(instance, plan, options);
      ADD_FAILURE() << "bad routes were smoothed";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("T9"), std::string::npos) << e.what();
    }
  }
}

// A deadline already passed: no route is smoothed, each keeps its input path and times exactly (valid as they
// were), says why in a note, and the plan's method record counts them.
TEST(PlanSmoothing, RoutesTheDeadlineStopsKeepTheirPathsWithANote) {
  const Instance instance = read_scenario("tests/data/validation/Scenario.json");
  const Plan plan = read_plan("tests/data/validation/Valid.json");
  PlanSmoothingOptions options;
  options.threads = 2;
  options.smoothing.deadline = std::chrono::steady_clock::now();
  const PlanSmoothing out = smooth_plan(instance, plan, options);
  std::size_t with_tasks = 0;
  ASSERT_EQ(out.plan.routes.size(), plan.routes.size());
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const Route& before = plan.routes[k];
    const Route& after = out.plan.routes[k];
    if (before.tasks.empty()) continue;
    ++with_tasks;
    EXPECT_EQ(after.path, before.path) << after.vehicle;
    EXPECT_EQ(after.times, before.times) << after.vehicle;
    ASSERT_FALSE(after.notes.empty()) << after.vehicle;
    EXPECT_EQ(after.notes.back(), kStoppedByDeadlineNote);
  }
  ASSERT_GT(with_tasks, 0u);
  EXPECT_EQ(out.stopped_routes, with_tasks);
  const MethodValue* counted = find_method(out.plan.method, "smoothing.routes_stopped_by_time_limit");
  ASSERT_NE(counted, nullptr);
  EXPECT_EQ(std::get<std::int64_t>(*counted), static_cast<std::int64_t>(with_tasks));
}

// A deadline that does not come in time changes nothing: the same bytes as without one.
TEST(PlanSmoothing, ADeadlineNotReachedLeavesThePlanAsWithout) {
  const Instance instance = read_scenario("tests/data/validation/Scenario.json");
  const Plan plan = read_plan("tests/data/validation/Valid.json");
  PlanSmoothingOptions free, timed;
  timed.smoothing.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  const PlanSmoothing with = smooth_plan(instance, plan, timed);
  EXPECT_EQ(with.stopped_routes, 0u);
  EXPECT_EQ(plan_to_json(with.plan), plan_to_json(smooth_plan(instance, plan, free).plan));
}

TEST(PlanSmoothing, NegativeThreadCountsAreRefused) {
  PlanSmoothingOptions options;
  options.threads = -1;
  EXPECT_NE(options.invalid_reason(), "");
}

}  // namespace
}  // namespace rescueplan::smoothing
