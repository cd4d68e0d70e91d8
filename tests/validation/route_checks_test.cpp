// The validator's per-route checks, its codes' names, and the shared payload/range tolerance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "formulation/evaluate.h"
#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "formulation/tolerance.h"
#include "validation/route_safety.h"
#include "validation/validate.h"

namespace rescueplan::validation {
namespace {

const std::string kDir = "tests/data/validation/";

TEST(ViolationCodes, NamesAreThoseWrittenInPlansAndRoundTrip) {
  // The strings are a file format (docs/validation.md): they must never change.
  const std::vector<std::pair<ViolationCode, std::string>> names = {
      {ViolationCode::task_missing, "task-missing"},         {ViolationCode::task_duplicated, "task-duplicated"},
      {ViolationCode::task_unknown, "task-unknown"},         {ViolationCode::vehicle_unknown, "vehicle-unknown"},
      {ViolationCode::vehicle_reused, "vehicle-reused"},     {ViolationCode::payload_exceeded, "payload-exceeded"},
      {ViolationCode::range_exceeded, "range-exceeded"},     {ViolationCode::path_not_at_base, "path-not-at-base"},
      {ViolationCode::task_not_on_path, "task-not-on-path"}, {ViolationCode::out_of_bounds, "out-of-bounds"},
      {ViolationCode::clearance, "clearance"},               {ViolationCode::curvature, "curvature"},
      {ViolationCode::summary_mismatch, "summary-mismatch"}, {ViolationCode::times_invalid, "times-invalid"},
      {ViolationCode::separation, "separation"}};
  for (const auto& [code, name] : names) {
    EXPECT_EQ(to_string(code), name);
    EXPECT_EQ(violation_code(name), code) << name;
  }
  EXPECT_FALSE(violation_code("some-other-tool's-code"));
}

std::vector<std::string> codes_of(const std::vector<Violation>& violations) {
  std::vector<std::string> out;
  for (const Violation& v : violations) out.push_back(v.code + " " + v.where);
  return out;
}

class RouteFixture : public ::testing::TestWithParam<const char*> {};

TEST_P(RouteFixture, ValidateRouteFindsWhatValidatePlanFindsForThatRoute) {
  const Instance instance = read_scenario(kDir + "Scenario.json");
  const Plan plan = read_plan(kDir + GetParam() + ".json");
  const ValidationReport whole = validate_plan(instance, plan);
  for (const Route& route : plan.routes) {
    std::vector<Violation> expected;
    for (const Violation& v : whole.violations)
      if (v.vehicle == route.vehicle && !has_code(v, ViolationCode::task_duplicated) &&
          !has_code(v, ViolationCode::vehicle_reused))
        expected.push_back(v);
    EXPECT_EQ(codes_of(validate_route(instance, route).violations), codes_of(expected)) << route.vehicle;
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, RouteFixture,
                         ::testing::Values("Valid", "TaskUnknown", "VehicleUnknown", "PayloadExceeded", "RangeExceeded",
                                           "PathNotAtBase", "TaskNotOnPath", "OutOfBounds", "Clearance",
                                           "SummaryMismatch", "TimesInvalid"));

// A route timed by its own `times` that reaches a task before the task's release breaks the release;
// without times the timing rule waits, and the same route keeps it.
TEST(RouteChecks, ATimedRouteThatReachesATaskBeforeItsReleaseBreaksIt) {
  Instance::Data d = read_scenario(kDir + "Scenario.json").data();
  const Instance free(d);
  Route route = read_plan(kDir + "Valid.json").routes.front();  // uav-1: T1
  const double arrival = evaluate_route(free, route).arrivals_s.at(0);
  d.tasks[*free.task_index("T1")].release_s = arrival + 50.0;
  const Instance released(d);
  const auto has_release_violation = [](const ValidationReport& r) {
    return std::any_of(r.violations.begin(), r.violations.end(), [](const Violation& v) {
      return has_code(v, ViolationCode::task_before_release) && v.where == "T1" && std::abs(v.amount - 50.0) < 1e-6;
    });
  };
  EXPECT_FALSE(has_release_violation(validate_route(released, route)));
  EXPECT_NEAR(evaluate_route(released, route).arrivals_s.at(0), arrival + 50.0, 1e-9);
  // The same path at the vehicle's speed, with its times written out: no wait in them.
  const double speed = free.type_of_vehicle(route.vehicle)->speed_mps;
  std::vector<double> times{0.0};
  for (std::size_t i = 1; i < route.path.size(); ++i)
    times.push_back(times.back() + geometry::distance(route.path[i - 1], route.path[i]) / speed);
  route.times = times;
  EXPECT_TRUE(has_release_violation(validate_route(released, route)));
  EXPECT_FALSE(has_release_violation(validate_route(free, route)));
}

TEST(RouteSafety, AClearanceBreachIsLessSafeAndTheSameRouteIsNot) {
  const Instance instance = read_scenario(kDir + "Scenario.json");
  const Plan valid = read_plan(kDir + "Valid.json");
  const Plan clearance = read_plan(kDir + "Clearance.json");
  const auto route_of = [](const Plan& p, const std::string& vehicle) {
    return *std::find_if(p.routes.begin(), p.routes.end(), [&](const Route& r) { return r.vehicle == vehicle; });
  };
  const Route good = route_of(valid, "uav-1"), bad = route_of(clearance, "uav-1");
  EXPECT_TRUE(less_safe(instance, good, bad));
  EXPECT_FALSE(less_safe(instance, bad, good));
  EXPECT_FALSE(less_safe(instance, good, good));
}

// Seventeen significant digits: reads back as the same double.
std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// One UGV with a 50 kg payload and six tasks on a line; `demands` in task order.
Instance line_scenario(const std::vector<double>& demands) {
  std::string tasks;
  for (std::size_t k = 0; k < demands.size(); ++k)
    tasks += (k ? "," : "") + std::string("{\"id\": \"T") + std::to_string(k + 1) + "\", \"position\": [" +
             std::to_string(100 * (k + 1)) + ", 0], \"demand\": " + number(demands[k]) + "}";
  return parse_scenario(R"({"name": "load-round-off", "bounds": [[-1000, -1000], [1000, 1000]], "base": [0, 0],
    "safety_distance": 0, "obstacles": [], "tasks": [)" + tasks + R"(],
    "vehicle_types": [{"name": "ugv", "kind": "ground", "count": 1, "speed": 5, "range": 100000, "payload": 50}]})",
                        "load-round-off");
}

Plan serve_all_in_order(const Instance& instance) {
  Plan plan;
  plan.scenario = instance.name();
  Route r;
  r.vehicle = "ugv-1";
  r.path.push_back(instance.base());
  for (const Task& t : instance.tasks()) {
    r.tasks.push_back(t.id);
    r.path.push_back(t.position);
  }
  r.path.push_back(instance.base());
  plan.routes = {r};
  return with_recomputed_metrics(instance, plan);
}

TEST(LimitTolerance, LoadsThatSumTo50PlusRoundOffAreWithinA50KgPayload) {
  const Instance instance = line_scenario({0.4, 15.1, 5.1, 2.3, 12.5, 14.6});
  const Plan plan = serve_all_in_order(instance);
  ASSERT_EQ(plan.routes[0].load_kg, 50.00000000000001);  // summation round-off, left to right
  EXPECT_TRUE(within_limit(plan.routes[0].load_kg, 50.0));
  EXPECT_TRUE(check_limits(instance.vehicle_types()[0], evaluate_route(instance, plan.routes[0])).payload);
  const ValidationReport r = validate_plan(instance, plan);
  EXPECT_TRUE(r.valid()) << (r.valid() ? "" : format_violation(r.violations.front()));
}

TEST(LimitTolerance, AnOverloadOfATenMillionthIsFlagged) {
  // 50.000005 kg: within the 1e-6 the validator once allowed, beyond the shared 1e-9.
  const Instance instance = line_scenario({0.4, 15.1, 5.1, 2.3, 12.5, 14.600005});
  const Plan plan = serve_all_in_order(instance);
  EXPECT_FALSE(within_limit(plan.routes[0].load_kg, 50.0));
  const ValidationReport r = validate_plan(instance, plan);
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_TRUE(has_code(r.violations[0], ViolationCode::payload_exceeded));
}

}  // namespace
}  // namespace rescueplan::validation
