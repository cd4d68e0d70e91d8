// The medical mission model through the whole pipeline: whatever the method and objective, a plan either
// keeps every deadline, release, sortie count and per-sortie limit (the validator accepts it) or says it is
// infeasible and why; it never claims feasibility it does not have. mission-15-released is mission-15 with
// five casualties known only from 400-1500 s.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <tuple>

#include "formulation/evaluate.h"
#include "formulation/load_instance.h"
#include "pipeline/methods.h"
#include "pipeline/solve.h"
#include "validation/validate.h"

namespace rescueplan::pipeline {
namespace {

using Case = std::tuple<std::string, Allocation, Objective, Smoothing>;

class MissionPlan : public ::testing::TestWithParam<Case> {};

TEST_P(MissionPlan, IsValidOrSaysWhyNot) {
  const auto& [file, allocation, objective, smoothing] = GetParam();
  const Instance instance = load_instance(file);
  SolveOptions options;
  options.allocation = allocation;
  options.objective = objective;
  options.smoothing = smoothing;
  options.ga.population = options.ega.ga.population = 40;
  options.ga.stop.max_generations = options.ega.ga.stop.max_generations = 40;
  // Few iterations: the test asks whether the plan keeps the rules, not how good it is (bench mission).
  options.memetic.max_iterations = 200;
  options.memetic.max_iterations_no_improvement = 100;
  const Plan plan = solve(instance, options).plan;
  const validation::ValidationReport verdict = validation::validate_plan(instance, plan);
  if (plan.status == PlanStatus::feasible || plan.status == PlanStatus::optimal) {
    EXPECT_TRUE(verdict.valid()) << verdict.violations.front().code << ": " << verdict.violations.front().message;
    ASSERT_TRUE(plan.summary.late_tasks.has_value());
    EXPECT_EQ(*plan.summary.late_tasks, 0);
    for (const Route& r : plan.routes) {
      const VehicleType& type = *instance.type_of_vehicle(r.vehicle);
      EXPECT_LE(sorties_of(r).size(), static_cast<std::size_t>(type.sorties)) << r.vehicle;
      ASSERT_TRUE(r.arrivals.has_value()) << r.vehicle;
      for (std::size_t i = 0; i < r.tasks.size(); ++i) {
        const Task& task = instance.tasks()[*instance.task_index(r.tasks[i])];
        EXPECT_LE((*r.arrivals)[i], task.deadline_s * (1 + 1e-9)) << r.vehicle << " " << task.id;
        EXPECT_GE((*r.arrivals)[i], task.release_s * (1 - 1e-9)) << r.vehicle << " " << task.id;
      }
    }
  } else {
    EXPECT_FALSE(plan.reason.empty() && verdict.valid()) << "an infeasible plan must say why";
  }
}

std::string name_of_case(const ::testing::TestParamInfo<Case>& info) {
  const auto& [file, allocation, objective, smoothing] = info.param;
  const std::string stem = file.find("released") != std::string::npos     ? "Mission15Released"
                           : file.find("mission-15") != std::string::npos ? "Mission15"
                                                                          : "Fixture";
  return stem + "_" + name_of(allocation) + "_" + to_string(objective) + "_" + name_of(smoothing);
}

INSTANTIATE_TEST_SUITE_P(
    PaperMethods, MissionPlan,
    ::testing::Combine(::testing::Values("tests/data/validation/MissionScenario.json", "tests/data/mission/mission-15.json",
                                         "tests/data/mission/mission-15-released.json"),
                       ::testing::Values(Allocation::constructive, Allocation::random, Allocation::kmeans, Allocation::ga,
                                         Allocation::ega, Allocation::memetic),
                       ::testing::Values(Objective::makespan, Objective::latency),
                       ::testing::Values(Smoothing::none, Smoothing::ceres)),
    name_of_case);

// The greedy insertion under the mission model keeps every deadline where mission-15's fleet allows it
// (the memetic and the DP show it does): the deadline-blind insertion it replaced reached T10 or T13 late.
TEST(MissionPlan, TheConstructiveInsertionKeepsEveryDeadline) {
  for (const char* file : {"tests/data/mission/mission-15.json", "tests/data/mission/mission-15-released.json"})
    for (Objective objective : {Objective::latency, Objective::makespan}) {
      const Instance instance = load_instance(file);
      SolveOptions options;
      options.allocation = Allocation::constructive;
      options.objective = objective;
      options.smoothing = Smoothing::none;
      const Plan plan = solve(instance, options).plan;
      EXPECT_EQ(plan.status, PlanStatus::feasible) << file << " " << to_string(objective) << ": " << plan.reason;
      ASSERT_TRUE(plan.summary.late_tasks.has_value());
      EXPECT_EQ(*plan.summary.late_tasks, 0) << file << " " << to_string(objective);
      EXPECT_TRUE(validation::validate_plan(instance, plan).valid()) << file << " " << to_string(objective);
    }
}

TEST(MissionPlan, SortiesReturnToTheBaseAndLatencyIsTheSumOfPriorityTimesArrival) {
  const Instance instance = load_instance("tests/data/validation/MissionScenario.json");
  SolveOptions options;
  options.objective = Objective::latency;
  options.smoothing = Smoothing::none;
  const Plan plan = solve(instance, options).plan;
  ASSERT_EQ(plan.status, PlanStatus::feasible) << plan.reason;
  double latency = 0.0;
  for (const Route& r : plan.routes) {
    // The path passes the base once between two sorties, besides its two ends.
    std::size_t at_base = 0;
    for (const geometry::Point& p : r.path) at_base += geometry::distance(p, instance.base()) < 1e-9;
    EXPECT_EQ(at_base, sorties_of(r).size() + 1) << r.vehicle;
    for (std::size_t i = 0; i < r.tasks.size(); ++i)
      latency += instance.tasks()[*instance.task_index(r.tasks[i])].priority * (*r.arrivals)[i];
  }
  EXPECT_NEAR(*plan.summary.weighted_latency_s, latency, 1e-6);
  // T1 and T2 (3 kg each) cannot share the 5 kg drone's sortie: at least two sorties.
  EXPECT_GE(sorties_of(plan.routes.front()).size(), 2u);
}

TEST(MissionPlan, ASmoothedPlanThatMakesATaskLateSaysSo) {
  // T3 is reached at 310.28 s at constant speed; the speed profile (a stop at T4 for its service, then
  // accelerating) reaches it later. With its deadline at 311 s the geodesic plan keeps it and the smoothed
  // one cannot: the smoothed plan must count the late task and be infeasible, never hide it.
  Instance::Data d = load_instance("tests/data/validation/MissionScenario.json").data();
  d.tasks[2].deadline_s = 311.0;
  const Instance instance(d);
  SolveOptions options;
  options.allocation = Allocation::exact;
  options.objective = Objective::latency;
  options.smoothing = Smoothing::none;
  const Plan geodesic = solve(instance, options).plan;
  ASSERT_EQ(geodesic.status, PlanStatus::optimal) << geodesic.reason;
  ASSERT_EQ(geodesic.routes.front().tasks[1], "T3");
  options.smoothing = Smoothing::ceres;
  const Plan smoothed = solve(instance, options).plan;
  ASSERT_TRUE(smoothed.summary.late_tasks.has_value());
  EXPECT_EQ(*smoothed.summary.late_tasks, 1);
  EXPECT_EQ(smoothed.status, PlanStatus::infeasible);
  EXPECT_TRUE(std::any_of(smoothed.violations.begin(), smoothed.violations.end(),
                          [](const Violation& v) { return v.code == "deadline-missed" && v.where == "T3"; }));
}

}  // namespace
}  // namespace rescueplan::pipeline
