// The plan reader and writer: round trip, deterministic bytes, refusals that name the field.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>

#include "formulation/input_error.h"
#include "formulation/plan_io.h"
#include "tests/formulation/test_data.h"

namespace rescueplan {
namespace {

// A plan that uses every field the format has, so that a round trip exercises all of them.
Plan full_plan() {
  Plan plan;
  plan.scenario = "valid";
  set_method(plan.method, "allocation", std::string("ega"));
  set_method(plan.method, "seed", std::int64_t{7});
  set_method(plan.method, "time_limit_s", 2.5);
  set_method(plan.method, "warm_start", true);
  plan.status = PlanStatus::infeasible;
  plan.reason = "T3 is out of range";
  plan.summary = {250.125, 2800.5, 5000.75, 1234.5, 1};
  Route a;
  a.vehicle = "uav-1";
  a.tasks = {"T1", "T2"};
  a.distance_m = 1600.0;
  a.duration_s = 250.0;
  a.load_kg = 5.0;
  a.path = {{0, 0}, {300, 400}, {600, 0}, {0, 0}};
  Route b;
  b.vehicle = "ugv-1";
  b.tasks = {"T3"};
  b.distance_m = 1200.1;
  b.duration_s = 0.1 + 0.2;  // not a short decimal: the writer must keep every bit
  b.load_kg = 10.0;
  b.path = {{0, 0}, {-300, 0.3}, {0, -400}, {0, 0}};
  b.times = std::vector<double>{0.0, 70.0, 180.0, 333.0};
  b.arrivals = std::vector<double>{70.0};
  a.sorties = {{"T1"}, {"T2"}};
  a.arrivals = std::vector<double>{50.0, 190.25};
  plan.routes = {a, b};
  // A certificate with no bound and no gap: written as null, read back as none.
  Certificate c;
  c.objective = "latency";
  c.objective_value = 1234.5;
  c.lower_bound_name = "none";
  plan.certificate = c;
  plan.violations.push_back({"range-exceeded", "ugv-1", "T3", 12.5, "ugv-1 travels 12.5 m beyond its range"});
  return plan;
}

void expect_same_plan(const Plan& x, const Plan& y) {
  EXPECT_EQ(x.scenario, y.scenario);
  EXPECT_EQ(x.method, y.method);
  EXPECT_EQ(x.status, y.status);
  EXPECT_EQ(x.reason, y.reason);
  EXPECT_EQ(x.summary.makespan_s, y.summary.makespan_s);
  EXPECT_EQ(x.summary.total_distance_m, y.summary.total_distance_m);
  EXPECT_EQ(x.summary.energy_j, y.summary.energy_j);
  EXPECT_EQ(x.summary.weighted_latency_s, y.summary.weighted_latency_s);
  EXPECT_EQ(x.summary.late_tasks, y.summary.late_tasks);
  ASSERT_EQ(x.certificate.has_value(), y.certificate.has_value());
  if (x.certificate) {
    EXPECT_EQ(x.certificate->objective, y.certificate->objective);
    EXPECT_EQ(x.certificate->objective_value, y.certificate->objective_value);
    EXPECT_EQ(std::isnan(x.certificate->lower_bound), std::isnan(y.certificate->lower_bound));
    EXPECT_EQ(std::isnan(x.certificate->gap_pct), std::isnan(y.certificate->gap_pct));
  }
  ASSERT_EQ(x.routes.size(), y.routes.size());
  for (std::size_t k = 0; k < x.routes.size(); ++k) {
    SCOPED_TRACE("route " + std::to_string(k));
    EXPECT_EQ(x.routes[k].vehicle, y.routes[k].vehicle);
    EXPECT_EQ(x.routes[k].tasks, y.routes[k].tasks);
    EXPECT_EQ(x.routes[k].distance_m, y.routes[k].distance_m);
    EXPECT_EQ(x.routes[k].duration_s, y.routes[k].duration_s);
    EXPECT_EQ(x.routes[k].load_kg, y.routes[k].load_kg);
    EXPECT_EQ(x.routes[k].path, y.routes[k].path);
    EXPECT_EQ(x.routes[k].times, y.routes[k].times);
    EXPECT_EQ(x.routes[k].sorties, y.routes[k].sorties);
    EXPECT_EQ(x.routes[k].arrivals, y.routes[k].arrivals);
  }
  ASSERT_EQ(x.violations.size(), y.violations.size());
  for (std::size_t k = 0; k < x.violations.size(); ++k) {
    EXPECT_EQ(x.violations[k].code, y.violations[k].code);
    EXPECT_EQ(x.violations[k].vehicle, y.violations[k].vehicle);
    EXPECT_EQ(x.violations[k].where, y.violations[k].where);
    EXPECT_EQ(x.violations[k].amount, y.violations[k].amount);
    EXPECT_EQ(x.violations[k].message, y.violations[k].message);
  }
}

TEST(PlanJson, WrittenPlanReadsBackEqual) {
  const Plan plan = full_plan();
  expect_same_plan(parse_plan(plan_to_json(plan), "plan.json"), plan);
}

TEST(PlanJson, SamePlanGivesByteIdenticalOutput) {
  const Plan plan = full_plan();
  const std::string once = plan_to_json(plan);
  EXPECT_EQ(plan_to_json(full_plan()), once);
  EXPECT_EQ(plan_to_json(parse_plan(once, "plan.json")), once);
}

TEST(PlanJson, TheStreamedFileHasTheSameBytes) {
  const Plan plan = full_plan();
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("rescueplan-streamed-plan-" + std::to_string(::getpid()) + ".json");
  write_plan(file, plan);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  std::filesystem::remove(file);
  EXPECT_EQ(bytes.str(), plan_to_json(plan));
}

TEST(PlanJson, MethodValuesKeepTheirTypes) {
  const Plan back = parse_plan(plan_to_json(full_plan()), "plan.json");
  ASSERT_NE(find_method(back.method, "seed"), nullptr);
  EXPECT_EQ(std::get<std::int64_t>(*find_method(back.method, "seed")), 7);
  EXPECT_EQ(std::get<double>(*find_method(back.method, "time_limit_s")), 2.5);
  EXPECT_EQ(std::get<bool>(*find_method(back.method, "warm_start")), true);
  EXPECT_EQ(std::get<std::string>(*find_method(back.method, "allocation")), "ega");
}

TEST(PlanJson, FieldsAppearInTheDocumentedOrder) {
  const std::string json = plan_to_json(full_plan());
  std::size_t at = 0;
  for (const char* key : {"\"scenario\"", "\"method\"", "\"status\"", "\"reason\"", "\"summary\"", "\"routes\"",
                          "\"vehicle\"", "\"tasks\"", "\"distance_m\"", "\"duration_s\"", "\"load_kg\"", "\"path\""}) {
    const std::size_t found = json.find(key, at);
    ASSERT_NE(found, std::string::npos) << key;
    at = found;
  }
}

TEST(PlanJson, FeasiblePlanOmitsReasonAndViolations) {
  Plan plan = full_plan();
  plan.status = PlanStatus::feasible;
  plan.reason.clear();
  plan.violations.clear();
  const std::string json = plan_to_json(plan);
  EXPECT_EQ(json.find("\"reason\""), std::string::npos);
  EXPECT_EQ(json.find("\"violations\""), std::string::npos);
}

void expect_plan_refused(const std::string& fixture, const std::string& field, const std::string& problem) {
  const auto path = testing::test_data("plans/" + fixture + ".json");
  try {
    read_plan(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string prefix = path.string() + ": " + field + ": ";
    EXPECT_TRUE(message.starts_with(prefix)) << "message: " << message << "\nexpected prefix: " << prefix;
    EXPECT_NE(message.find(problem), std::string::npos) << "message: " << message << "\nexpected: " << problem;
  }
}

TEST(PlanRefusal, MissingStatusNamesTheField) {
  expect_plan_refused("MissingStatus", "status", "required field is missing");
}
TEST(PlanRefusal, UnknownStatusNamesTheValue) { expect_plan_refused("UnknownStatus", "status", "unknown value \"done\""); }
TEST(PlanRefusal, StringDistanceNamesRouteField) {
  expect_plan_refused("WrongTypeDistance", "routes[0].distance_m", "expected a number, got string");
}
TEST(PlanRefusal, NumberTaskIdNamesTheListEntry) {
  expect_plan_refused("WrongTypeTaskId", "routes[0].tasks[1]", "expected a string, got number");
}
TEST(PlanRefusal, OneCoordinatePathPointNamesThePoint) {
  expect_plan_refused("BadPathPoint", "routes[0].path[1]", "expected a point [x, y]");
}

TEST(PlanRefusal, MalformedJsonNamesTheSource) {
  try {
    parse_plan("{\"status\": ", "broken-plan.json");
    FAIL() << "truncated JSON was accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("broken-plan.json: ")) << e.what();
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos) << e.what();
  }
}

TEST(PlanRefusal, OverflowingNumberIsInputErrorNamingTheField) {
  try {
    parse_plan(R"({"status": "feasible", "summary": {"makespan_s": 1e999}})", "overflow-plan.json");
    FAIL() << "1e999 was accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("overflow-plan.json: summary.makespan_s: ")) << e.what();
  }
}

}  // namespace
}  // namespace rescueplan
