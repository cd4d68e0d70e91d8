// One fixture plan per violation code (tests/data/validation, made by make_fixtures.py from Valid.json).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "validation/validate.h"

namespace rescueplan::validation {
namespace {

const std::string kDir = "tests/data/validation/";

bool has_code(const ValidationReport& r, ViolationCode code) {
  return std::any_of(r.violations.begin(), r.violations.end(), [&](const Violation& v) { return validation::has_code(v, code); });
}

std::string codes(const ValidationReport& r) {
  std::string s;
  for (const Violation& v : r.violations) s += v.code + " ";
  return s;
}

TEST(ValidationFixture, ValidPlanHasNoViolationsOrWarnings) {
  const Instance instance = read_scenario(kDir + "Scenario.json");
  const ValidationReport r = validate_plan(instance, read_plan(kDir + "Valid.json"));
  EXPECT_TRUE(r.valid()) << codes(r);
  EXPECT_TRUE(r.warnings.empty());
}

struct Case {
  const char* fixture;
  ViolationCode code;
};

class ViolationFixture : public ::testing::TestWithParam<Case> {};

TEST_P(ViolationFixture, IsReportedWithItsCode) {
  const Instance instance = read_scenario(kDir + "Scenario.json");
  const ValidationReport r = validate_plan(instance, read_plan(kDir + GetParam().fixture + ".json"));
  EXPECT_FALSE(r.valid());
  EXPECT_TRUE(has_code(r, GetParam().code)) << "got: " << codes(r);
  for (const Violation& v : r.violations) EXPECT_FALSE(v.message.empty());
}

INSTANTIATE_TEST_SUITE_P(EveryCode, ViolationFixture,
                         ::testing::Values(Case{"TaskMissing", ViolationCode::task_missing}, Case{"TaskDuplicated", ViolationCode::task_duplicated},
                                           Case{"TaskUnknown", ViolationCode::task_unknown}, Case{"VehicleUnknown", ViolationCode::vehicle_unknown},
                                           Case{"VehicleReused", ViolationCode::vehicle_reused},
                                           Case{"PayloadExceeded", ViolationCode::payload_exceeded},
                                           Case{"RangeExceeded", ViolationCode::range_exceeded},
                                           Case{"PathNotAtBase", ViolationCode::path_not_at_base},
                                           Case{"TaskNotOnPath", ViolationCode::task_not_on_path}, Case{"OutOfBounds", ViolationCode::out_of_bounds},
                                           Case{"Clearance", ViolationCode::clearance}, Case{"SummaryMismatch", ViolationCode::summary_mismatch},
                                           Case{"TimesInvalid", ViolationCode::times_invalid}),
                         [](const auto& info) { return std::string(info.param.fixture); });

TEST(ValidationFixture, GeodesicCornersAtTasksBreakAMinimumTurnRadius) {
  // The same plan, for a UGV that cannot turn tighter than 20 m: its geodesic turns sharply at the tasks.
  const Instance instance = read_scenario(kDir + "ScenarioTurnRadius.json");
  const ValidationReport r = validate_plan(instance, read_plan(kDir + "Valid.json"));
  EXPECT_TRUE(has_code(r, ViolationCode::curvature)) << codes(r);
  for (const Violation& v : r.violations) EXPECT_TRUE(validation::has_code(v, ViolationCode::curvature)) << v.code;
}

TEST(ValidationFixture, ClearanceAmountIsHowFarInsideTheSafetyDistance) {
  const Instance instance = read_scenario(kDir + "Scenario.json");
  const ValidationReport r = validate_plan(instance, read_plan(kDir + "Clearance.json"));
  // The segment (0,0)-(4000,0) runs through the centre of obstacle 0 (radius 400, safety 50).
  const auto it = std::find_if(r.violations.begin(), r.violations.end(), [](const Violation& v) { return validation::has_code(v, ViolationCode::clearance); });
  ASSERT_NE(it, r.violations.end());
  EXPECT_NEAR(it->amount, 450.0, 1e-9);
  EXPECT_EQ(it->vehicle, "uav-1");
}

TEST(ValidationFixture, GroundObstaclesDoNotBlockAircraft) {
  // uav-1 flying straight over the "ground" obstacle at (0, 2000) is clear; a ground vehicle is not.
  const Instance instance = read_scenario(kDir + "Scenario.json");
  Plan plan;
  plan.scenario = instance.name();
  Route r;
  r.vehicle = "uav-2";
  r.tasks = {"T2"};
  r.path = {{0, 0}, {0, 4000}, {0, 0}};
  plan.routes = {r};
  ValidationReport air = validate_plan(instance, plan);
  EXPECT_FALSE(has_code(air, ViolationCode::clearance)) << codes(air);
  plan.routes[0].vehicle = "ugv-1";
  ValidationReport ground = validate_plan(instance, plan);
  EXPECT_TRUE(has_code(ground, ViolationCode::clearance)) << codes(ground);
}

// The medical mission fixtures (tests/data/validation/Mission*, made by make_mission_fixtures.py): one UAV
// flying three sorties, T4 T3 | T1 | T2, with deadlines on T3 and T4.
struct MissionCase {
  const char* scenario;
  const char* plan;
  ViolationCode code;
  const char* where;  // the violation's `where`, when it must be exactly that
};

class MissionFixture : public ::testing::TestWithParam<MissionCase> {};

TEST(MissionValidation, TheValidPlanIsValidAndItsArrivalsAreTheTimingRule) {
  const Instance instance = read_scenario(kDir + "MissionScenario.json");
  const Plan plan = read_plan(kDir + "MissionValid.json");
  const ValidationReport r = validate_plan(instance, plan);
  EXPECT_TRUE(r.valid()) << codes(r);
  // By hand: T4 at 100 s (serve 30 s), T3 at 130 + 180.28 s, back at 490.28 s, turnaround 60 s, T1 at
  // 650.28 s, back 780.28 s, turnaround, T2 at 1040.28 s, back at 1270.28 s.
  const double t3 = 130.0 + std::hypot(1000.0, 1500.0) / 10.0;
  ASSERT_TRUE(plan.routes[0].arrivals.has_value());
  const double t1 = t3 + 30.0 + 150.0 + 60.0 + 100.0;
  const std::vector<double> expected{100.0, t3, t1, t1 + 30.0 + 100.0 + 60.0 + 200.0};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR((*plan.routes[0].arrivals)[i], expected[i], 1e-6) << i;
  EXPECT_NEAR(plan.routes[0].duration_s, expected[3] + 30.0 + 200.0, 1e-6);
  EXPECT_NEAR(*plan.summary.weighted_latency_s, 9.0 * 100.0 + 3.0 * t3 + expected[2] + expected[3], 1e-6);
  EXPECT_EQ(*plan.summary.late_tasks, 0);
}

TEST_P(MissionFixture, IsReportedWithItsCode) {
  const Instance instance = read_scenario(kDir + GetParam().scenario + ".json");
  const ValidationReport r = validate_plan(instance, read_plan(kDir + GetParam().plan + ".json"));
  EXPECT_FALSE(r.valid());
  const auto it = std::find_if(r.violations.begin(), r.violations.end(),
                               [](const Violation& v) { return validation::has_code(v, GetParam().code); });
  ASSERT_NE(it, r.violations.end()) << "got: " << codes(r);
  EXPECT_EQ(it->where, GetParam().where);
  for (const Violation& v : r.violations) EXPECT_FALSE(v.message.empty());
}

INSTANTIATE_TEST_SUITE_P(
    EveryMissionCode, MissionFixture,
    ::testing::Values(MissionCase{"MissionScenarioTightDeadline", "MissionValid", ViolationCode::deadline_missed, "T3"},
                      MissionCase{"MissionScenarioTwoSorties", "MissionValid", ViolationCode::sorties_exceeded, "sorties"},
                      MissionCase{"MissionScenarioShortRange", "MissionValid", ViolationCode::range_exceeded, "sortie 1"},
                      MissionCase{"MissionScenario", "MissionSortieNotClosed", ViolationCode::sortie_not_closed, "path"},
                      MissionCase{"MissionScenario", "MissionSortiesInvalid", ViolationCode::sorties_invalid, "sorties"},
                      MissionCase{"MissionScenario", "MissionArrivalsMismatch", ViolationCode::arrivals_mismatch, "T3"},
                      MissionCase{"MissionScenario", "MissionPayloadExceeded", ViolationCode::payload_exceeded, "sortie 2"},
                      MissionCase{"MissionScenario", "MissionLatencyMismatch", ViolationCode::summary_mismatch,
                                  "summary.weighted_latency_s"},
                      MissionCase{"MissionScenario", "MissionLateTasksMismatch", ViolationCode::summary_mismatch,
                                  "summary.late_tasks"}),
    [](const auto& info) { return std::string(info.param.plan) + "_" + info.param.scenario; });

TEST(MissionValidation, OnlyTheSecondSortieIsWithinAShortRange) {
  const Instance instance = read_scenario(kDir + "MissionScenarioShortRange.json");
  const ValidationReport r = validate_plan(instance, read_plan(kDir + "MissionValid.json"));
  std::vector<std::string> where;
  for (const Violation& v : r.violations)
    if (validation::has_code(v, ViolationCode::range_exceeded)) where.push_back(v.where);
  // Sortie 1 flies 4302.8 m, sortie 2 2000 m, sortie 3 4000 m against 3500 m.
  EXPECT_EQ(where, (std::vector<std::string>{"sortie 1", "sortie 3"}));
}

TEST(MissionValidation, APlanWithoutTheMissionFieldsIsNotFaultedForThem) {
  // A plan written before arrivals and latency existed: nothing to compare, and the rest still checked.
  const Instance instance = read_scenario(kDir + "MissionScenario.json");
  Plan plan = read_plan(kDir + "MissionValid.json");
  plan.routes[0].arrivals.reset();
  plan.summary.weighted_latency_s.reset();
  plan.summary.late_tasks.reset();
  EXPECT_TRUE(validate_plan(instance, plan).valid());
}

}  // namespace
}  // namespace rescueplan::validation
