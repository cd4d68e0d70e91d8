// The evaluator recomputes every number of a plan from the scenario and the paths. The plan below is made
// by hand on tests/data/scenarios/Valid.json; its numbers are worked out in the comments.

#include <stdexcept>

#include <gtest/gtest.h>

#include "formulation/evaluate.h"
#include "formulation/scenario_io.h"
#include "tests/formulation/test_data.h"

namespace rescueplan {
namespace {

// uav-1 (air, 10 m/s, 2 J/m) serves T1 (2 kg, 60 s) then T2 (3 kg, 30 s):
//   (0,0) -> (300,400) 500 m -> (600,0) 500 m -> (0,0) 600 m = 1600 m;
//   1600 / 10 + 60 + 30 = 250 s; load 5 kg; energy 2 * 1600 = 3200 J.
// ugv-1 (ground, 5 m/s, 1.5 J/m) serves T3 (10 kg, 0 s) by a detour through (-300, 0):
//   (0,0) -> (-300,0) 300 m -> (0,-400) 500 m -> (0,0) 400 m = 1200 m;
//   1200 / 5 = 240 s; load 10 kg; energy 1.5 * 1200 = 1800 J.
// Summary: makespan 250 s, total distance 2800 m, energy 5000 J.
Plan hand_made_plan() {
  Plan plan;
  plan.scenario = "valid";
  plan.status = PlanStatus::feasible;
  Route uav;
  uav.vehicle = "uav-1";
  uav.tasks = {"T1", "T2"};
  uav.path = {{0, 0}, {300, 400}, {600, 0}, {0, 0}};
  Route ugv;
  ugv.vehicle = "ugv-1";
  ugv.tasks = {"T3"};
  ugv.path = {{0, 0}, {-300, 0}, {0, -400}, {0, 0}};
  plan.routes = {uav, ugv};
  return plan;
}

class Evaluator : public ::testing::Test {
 protected:
  Instance instance = read_scenario(testing::scenario_fixture("Valid"));
};

TEST_F(Evaluator, RouteMetricsMatchTheHandComputedValues) {
  const Evaluation e = evaluate(instance, hand_made_plan());
  ASSERT_EQ(e.routes.size(), 2u);
  EXPECT_DOUBLE_EQ(e.routes[0].distance_m, 1600.0);
  EXPECT_DOUBLE_EQ(e.routes[0].duration_s, 250.0);
  EXPECT_DOUBLE_EQ(e.routes[0].load_kg, 5.0);
  EXPECT_DOUBLE_EQ(e.routes[0].energy_j, 3200.0);
  EXPECT_DOUBLE_EQ(e.routes[1].distance_m, 1200.0);
  EXPECT_DOUBLE_EQ(e.routes[1].duration_s, 240.0);
  EXPECT_DOUBLE_EQ(e.routes[1].load_kg, 10.0);
  EXPECT_DOUBLE_EQ(e.routes[1].energy_j, 1800.0);
}

TEST_F(Evaluator, SummaryIsLargestDurationAndSumsOfDistanceAndEnergy) {
  const Evaluation e = evaluate(instance, hand_made_plan());
  EXPECT_DOUBLE_EQ(e.summary.makespan_s, 250.0);
  EXPECT_DOUBLE_EQ(e.summary.total_distance_m, 2800.0);
  EXPECT_DOUBLE_EQ(e.summary.energy_j, 5000.0);
}

TEST_F(Evaluator, DistanceIsThePolylineLengthNotTheStraightLine) {
  // The ugv's detour is 1200 m; base -> T3 -> base in straight lines would be 800 m.
  EXPECT_DOUBLE_EQ(route_distance(instance, hand_made_plan().routes[1]), 1200.0);
}

TEST_F(Evaluator, SpeedProfileDurationIsTheLastTimeEntry) {
  Plan plan = hand_made_plan();
  plan.routes[1].times = std::vector<double>{0.0, 70.0, 180.0, 333.0};
  const Evaluation e = evaluate(instance, plan);
  EXPECT_DOUBLE_EQ(e.routes[1].duration_s, 333.0);
  EXPECT_DOUBLE_EQ(e.routes[1].distance_m, 1200.0);
  EXPECT_DOUBLE_EQ(e.summary.makespan_s, 333.0);
}

TEST_F(Evaluator, EmptyPlanHasZeroSummary) {
  Plan plan;
  const Evaluation e = evaluate(instance, plan);
  EXPECT_TRUE(e.routes.empty());
  EXPECT_DOUBLE_EQ(e.summary.makespan_s, 0.0);
  EXPECT_DOUBLE_EQ(e.summary.total_distance_m, 0.0);
  EXPECT_DOUBLE_EQ(e.summary.energy_j, 0.0);
}

TEST_F(Evaluator, RecomputedMetricsOverwriteWrongClaims) {
  Plan plan = hand_made_plan();
  for (Route& r : plan.routes) {
    r.distance_m = 1.0;
    r.duration_s = 2.0;
    r.load_kg = 3.0;
  }
  plan.summary = {99.0, 98.0, 97.0, {}, {}};
  const Plan fixed = with_recomputed_metrics(instance, plan);
  EXPECT_DOUBLE_EQ(fixed.routes[0].distance_m, 1600.0);
  EXPECT_DOUBLE_EQ(fixed.routes[0].duration_s, 250.0);
  EXPECT_DOUBLE_EQ(fixed.routes[0].load_kg, 5.0);
  EXPECT_DOUBLE_EQ(fixed.routes[1].distance_m, 1200.0);
  EXPECT_DOUBLE_EQ(fixed.routes[1].duration_s, 240.0);
  EXPECT_DOUBLE_EQ(fixed.routes[1].load_kg, 10.0);
  EXPECT_DOUBLE_EQ(fixed.summary.makespan_s, 250.0);
  EXPECT_DOUBLE_EQ(fixed.summary.total_distance_m, 2800.0);
  EXPECT_DOUBLE_EQ(fixed.summary.energy_j, 5000.0);
  // Everything else is kept.
  EXPECT_EQ(fixed.routes[0].tasks, plan.routes[0].tasks);
  EXPECT_EQ(fixed.routes[1].path, plan.routes[1].path);
  EXPECT_EQ(fixed.scenario, "valid");
}

TEST_F(Evaluator, UnknownVehicleIsRefused) {
  Plan plan = hand_made_plan();
  plan.routes[0].vehicle = "uav-3";
  EXPECT_THROW(evaluate(instance, plan), std::invalid_argument);
}

TEST_F(Evaluator, UnknownTaskIsRefused) {
  Plan plan = hand_made_plan();
  plan.routes[0].tasks.push_back("T9");
  EXPECT_THROW(evaluate(instance, plan), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan
