#include "viewer/plan_scenario_match.h"

#include <gtest/gtest.h>

#include "formulation/input_error.h"
#include "viewer_fixture.h"

namespace rescueplan::viewer {
namespace {

using viewer_testing::mission;
using viewer_testing::speed_plan;
using viewer_testing::times_plan;

std::string refusal(const Plan& plan) {
  try {
    require_plan_of_scenario(mission(), plan, "plan.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlanOfScenario, TheFixturesAreAccepted) {
  EXPECT_EQ(refusal(speed_plan()), "");
  EXPECT_EQ(refusal(times_plan()), "");
}

TEST(PlanOfScenario, AnotherScenarioIsRefused) {
  Plan plan = speed_plan();
  plan.scenario = "paper-15";
  EXPECT_EQ(refusal(plan), "plan.json: scenario: the plan is for scenario \"paper-15\", not for \"viewer-mission\"");
  plan.scenario = "";  // a plan that does not say is read as this scenario's
  EXPECT_EQ(refusal(plan), "");
}

TEST(PlanOfScenario, AnUnknownVehicleIsRefused) {
  Plan plan = speed_plan();
  plan.routes[1].vehicle = "uav-9";
  EXPECT_EQ(refusal(plan), "plan.json: routes[1].vehicle: no vehicle \"uav-9\" in scenario \"viewer-mission\"");
}

TEST(PlanOfScenario, AnUnknownTaskIsRefused) {
  Plan plan = speed_plan();
  plan.routes[0].tasks.push_back("T99");
  const std::size_t i = plan.routes[0].tasks.size() - 1;
  EXPECT_EQ(refusal(plan), "plan.json: routes[0].tasks[" + std::to_string(i) + "]: no task \"T99\" in scenario \"viewer-mission\"");
}

TEST(PlanOfScenario, TimesNotOnePerPointAreRefused) {
  Plan plan = times_plan();
  plan.routes[2].times->pop_back();
  const std::size_t n = plan.routes[2].path.size();
  EXPECT_EQ(refusal(plan), "plan.json: routes[2].times: " + std::to_string(n - 1) + " times for " + std::to_string(n) +
                               " path points (one per point)");
}

TEST(PlanOfScenario, DecreasingTimesAreRefused) {
  Plan plan = times_plan();
  (*plan.routes[0].times)[3] = (*plan.routes[0].times)[2] - 1.0;
  EXPECT_TRUE(refusal(plan).starts_with("plan.json: routes[0].times[3]: ")) << refusal(plan);
}

}  // namespace
}  // namespace rescueplan::viewer
