// One fixture plan per violation code (tests/data/validation, made by make_fixtures.py from Valid.json).

#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace
}  // namespace rescueplan::validation
