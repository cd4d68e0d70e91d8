// Hostile inputs to the readers: each fixture of tests/data named for its case is refused at once with a
// short message naming the file, the field and the problem, or (unknown fields) read with a warning.

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/atomic_file.h"
#include "formulation/benchmark_io.h"
#include "formulation/input_error.h"
#include "formulation/json_document.h"
#include "formulation/known_fields.h"
#include "formulation/load_instance.h"
#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "tests/formulation/test_data.h"

namespace rescueplan {
namespace {

using testing::test_data;

struct Refusal {
  std::string fixture;  // under tests/data
  std::string field;    // the field the message names after "<file>: "
  std::string problem;  // a substring of the rest
};

std::string repeated(const std::string& s, int n) {
  std::string r;
  for (int i = 0; i < n; ++i) r += s;
  return r;
}

void PrintTo(const Refusal& r, std::ostream* os) { *os << r.fixture; }

std::string test_name(const ::testing::TestParamInfo<Refusal>& info) {
  std::string name = info.param.fixture;  // "benchmarks/HugeCoordinate.vrp" -> benchmarks_HugeCoordinate_vrp
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class HostileInput : public ::testing::TestWithParam<Refusal> {};

// Refused as bad input, quickly, with "<file>: <field>: <problem>" in a message of bounded length.
TEST_P(HostileInput, IsRefusedQuicklyWithAShortMessageNamingTheField) {
  const Refusal& r = GetParam();
  const auto path = test_data(r.fixture);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const auto start = std::chrono::steady_clock::now();
  try {
    if (path.string().find("/plans/") != std::string::npos)
      read_plan(path);
    else
      load_instance(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string prefix = path.string() + ": " + r.field + ": ";
    EXPECT_TRUE(message.starts_with(prefix)) << "message: " << message.substr(0, 500) << "\nexpected prefix: " << prefix;
    EXPECT_NE(message.find(r.problem), std::string::npos) << "message: " << message.substr(0, 500) << "\nexpected: " << r.problem;
    EXPECT_LT(message.size(), path.string().size() + 600) << message.substr(0, 500);
  }
  // A limit, not a measurement: the refusals that used to run for a minute or exhaust memory now come
  // before any work of the instance's size.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

const std::vector<Refusal> refusals = {
    // JSON structure.
    {"scenarios/DuplicateKeyRadius.json", "obstacles[0].radius", "duplicate key"},
    {"scenarios/DuplicateKeyTasks.json", "tasks", "duplicate key"},
    {"plans/DuplicateVehicle.json", "routes[0].vehicle", "duplicate key"},
    // 100000 unclosed "[": the path where parsing stopped is cut to its first 200 characters.
    {"hostile/DeeplyNestedArray.json", shortened("tasks" + repeated("[0]", 100000)), "malformed JSON"},
    {"scenarios/LongDuplicateTaskId.json", "tasks[1].id", "more characters)"},
    // Figures that would overflow or lose their meaning later.
    {"scenarios/DenormalSpeed.json", "vehicle_types[0].speed", "below the least speed of 1e-06 m/s"},
    {"scenarios/HugeCoordinate.json", "bounds", "coordinates must be within +-1e+09 m"},
    {"scenarios/CountOverFleetLimit.json", "vehicle_types[0].count", "must be between 0 and 1000, got 1001"},
    {"scenarios/TotalFleetOverLimit.json", "vehicle_types", "1200 vehicles in all, more than the limit of 1000"},
    // Benchmark files.
    {"benchmarks/ExplicitDimensionFarAboveWeights.tsp", "EDGE_WEIGHT_SECTION", "expected 100020001 weights"},
    {"benchmarks/DimensionAboveLimit.tsp", "DIMENSION", "must be an integer between 1 and 10001, got \"100000\""},
    {"benchmarks/DimensionTrailingJunk.tsp", "DIMENSION", "got \"3abc\""},
    {"benchmarks/TrucksBeyondInt.vrp", "COMMENT (No of trucks)", "vehicle count \"99999999999\" must be between 1 and 1000"},
    {"benchmarks/x-k99999999999.vrp", "file name (-k)", "vehicle count \"99999999999\" must be between 1 and 1000"},
    {"benchmarks/AsymmetricFullMatrix.tsp", "EDGE_WEIGHT_SECTION", "entry (1, 2) is -4: weights must be >= 0"},
    {"benchmarks/AsymmetricPositiveFullMatrix.tsp", "EDGE_WEIGHT_SECTION",
     "entry (3, 2) is 7 but entry (2, 3) is 6: the matrix must be symmetric"},
    {"benchmarks/NegativeWeight.tsp", "EDGE_WEIGHT_SECTION", "entry (3, 2) is -6: weights must be >= 0"},
    {"benchmarks/DimensionBelowNodes.vrp", "NODE_COORD_SECTION", "more entries than DIMENSION (3)"},
    {"benchmarks/InfiniteCoordinate.vrp", "NODE_COORD_SECTION", "node 2: expected a finite number, got \"1e400\""},
    {"benchmarks/HugeCoordinate.vrp", "NODE_COORD_SECTION", "node 2: 1e+308 is beyond the limit of 1e+09"},
    {"benchmarks/CapacityTrailingJunk.vrp", "CAPACITY", "got \"100kg\""},
};

INSTANTIATE_TEST_SUITE_P(Fixtures, HostileInput, ::testing::ValuesIn(refusals), test_name);

TEST(HostileInput, VehicleOptionAboveTheFleetLimitIsRefused) {
  BenchmarkOptions options;
  options.vehicles = max_fleet_size + 1;
  const auto path = testing::benchmark_file("cvrp/P-n16-k8.vrp");
  try {
    read_benchmark(path, options);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicles: 1001 is more than the limit of 1000"), std::string::npos) << e.what();
  }
}

// --- unknown fields ------------------------------------------------------------------------------------

std::vector<std::string> unknown_fields_of(const std::string& fixture, const json_fields::KnownFields& known) {
  std::vector<std::string> unknown;
  json_fields::parse_document(read_file(test_data(fixture)), fixture, &known, &unknown);
  return unknown;
}

TEST(UnknownFields, ScenarioFieldsAreNamedWithTheirPath) {
  EXPECT_EQ(unknown_fields_of("scenarios/ValidWithUnknownFields.json", json_fields::scenario_fields()),
            (std::vector<std::string>{"tasks[2].dead_line", "vehicle_types[0].colour", "comment"}));
  // Still read: an unknown field is a warning, not a refusal.
  EXPECT_EQ(read_scenario(test_data("scenarios/ValidWithUnknownFields.json")).num_tasks(), 3u);
}

TEST(UnknownFields, PlanFieldsAreNamedAndTheFreeFormMethodIsNot) {
  EXPECT_EQ(unknown_fields_of("plans/UnknownFields.json", json_fields::plan_fields()),
            (std::vector<std::string>{"summary.makespan", "routes[0].lenght_m"}));
}

TEST(UnknownFields, MedicalMissionFieldsAreKnown) {
  EXPECT_EQ(unknown_fields_of("scenarios/ValidWithMedicalMissionFields.json", json_fields::scenario_fields()),
            std::vector<std::string>{});
  EXPECT_EQ(unknown_fields_of("plans/MedicalMissionFields.json", json_fields::plan_fields()), std::vector<std::string>{});
}

TEST(UnknownFields, EveryDocumentedFieldOfAValidScenarioIsKnown) {
  EXPECT_EQ(unknown_fields_of("scenarios/Valid.json", json_fields::scenario_fields()), std::vector<std::string>{});
}

TEST(UnknownFields, ManyAreCappedWithACount) {
  std::string text = "{";
  for (int i = 0; i < 30; ++i) text += "\"x" + std::to_string(i) + "\": 1,";
  text += "\"name\": \"n\"}";
  std::vector<std::string> unknown;
  json_fields::parse_document(text, "many", &json_fields::scenario_fields(), &unknown);
  ASSERT_EQ(unknown.size(), json_fields::max_reported_unknown_fields + 1);
  EXPECT_EQ(unknown.back(), "(and 10 more)");
}

// --- the writers -----------------------------------------------------------------------------------------

TEST(PlanWriter, RefusesANonFiniteFigureNamingItsField) {
  Plan plan;
  plan.scenario = "s";
  Route r;
  r.vehicle = "uav-1";
  r.distance_m = std::numeric_limits<double>::infinity();
  r.path = {{0, 0}, {0, 0}};
  plan.routes = {r, r};
  plan.routes[0].distance_m = 1.0;
  try {
    plan_to_json(plan);
    ADD_FAILURE() << "a plan with an infinite distance was written";
  } catch (const InputError&) {
    ADD_FAILURE() << "an internal error, not bad input";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("routes[1].distance_m is inf"), std::string::npos) << e.what();
  }
  plan.routes[1].distance_m = 2.0;
  plan.routes[1].path[1].x = std::nan("");
  try {
    plan_to_json(plan);
    ADD_FAILURE() << "a plan with a NaN path point was written";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("routes[1].path[1][0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rescueplan
