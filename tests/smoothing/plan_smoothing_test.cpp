#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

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

TEST(PlanSmoothing, NegativeThreadCountsAreRefused) {
  PlanSmoothingOptions options;
  options.threads = -1;
  EXPECT_NE(options.invalid_reason(), "");
}

}  // namespace
}  // namespace rescueplan::smoothing
