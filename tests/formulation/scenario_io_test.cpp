// The scenario reader and writer: every refusal names the file, the field and the problem; a valid file
// loads with the documented defaults and writes back unchanged.

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "formulation/input_error.h"
#include "formulation/load_instance.h"
#include "formulation/scenario_io.h"
#include "tests/formulation/test_data.h"
#include "tests/scenario_refusals.h"

namespace rescueplan {
namespace {

using testing::scenario_fixture;
using testing::scenario_refusals;

const testing::ScenarioRefusal& refusal(std::string_view fixture) {
  const auto it = std::find_if(scenario_refusals.begin(), scenario_refusals.end(),
                               [&](const auto& r) { return r.fixture == fixture; });
  if (it == scenario_refusals.end()) throw std::logic_error("no refusal listed for " + std::string(fixture));
  return *it;
}

// Reads the fixture, expects an InputError "<file>: <field>: <problem...>".
void expect_refused(std::string_view fixture) {
  const testing::ScenarioRefusal& r = refusal(fixture);
  const std::filesystem::path path = scenario_fixture(std::string(fixture));
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  try {
    read_scenario(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string prefix = path.string() + ": " + std::string(r.field) + ": ";
    EXPECT_TRUE(message.starts_with(prefix)) << "message: " << message << "\nexpected prefix: " << prefix;
    EXPECT_NE(message.find(r.problem), std::string::npos) << "message: " << message << "\nexpected: " << r.problem;
  }
}

TEST(ScenarioRefusal, TaskInsideObstacleNamesFieldAndObstacle) { expect_refused("TaskInsideObstacle"); }
TEST(ScenarioRefusal, NegativeRadiusNamesObstacleRadius) { expect_refused("NegativeRadius"); }
TEST(ScenarioRefusal, MissingTasksNamesMissingField) { expect_refused("MissingTasks"); }
TEST(ScenarioRefusal, MalformedJsonNamesWhereParsingStopped) { expect_refused("MalformedJson"); }
TEST(ScenarioRefusal, WrongTypeSpeedNamesExpectedType) { expect_refused("WrongTypeSpeed"); }
TEST(ScenarioRefusal, NonFiniteNumberNamesFieldOfOverflow) { expect_refused("NonFiniteNumber"); }
TEST(ScenarioRefusal, ZeroSpeedMustBePositive) { expect_refused("ZeroSpeed"); }
TEST(ScenarioRefusal, ZeroRangeMustBePositive) { expect_refused("ZeroRange"); }
TEST(ScenarioRefusal, NegativeDemandMustBeNonNegative) { expect_refused("NegativeDemand"); }
TEST(ScenarioRefusal, NegativePayloadMustBeNonNegative) { expect_refused("NegativePayload"); }
TEST(ScenarioRefusal, NegativeServiceTimeMustBeNonNegative) { expect_refused("NegativeServiceTime"); }
TEST(ScenarioRefusal, NegativeSafetyDistanceMustBeNonNegative) { expect_refused("NegativeSafetyDistance"); }
TEST(ScenarioRefusal, NegativeCountIsOutOfRange) { expect_refused("NegativeCount"); }
TEST(ScenarioRefusal, UnknownBlocksNamesTheValue) { expect_refused("UnknownBlocks"); }
TEST(ScenarioRefusal, UnknownKindNamesTheValue) { expect_refused("UnknownKind"); }
TEST(ScenarioRefusal, DuplicateTaskIdNamesTheSecondTask) { expect_refused("DuplicateTaskId"); }
TEST(ScenarioRefusal, DuplicateTypeNameNamesTheSecondType) { expect_refused("DuplicateTypeName"); }
TEST(ScenarioRefusal, BaseOutsideBoundsNamesPointAndBounds) { expect_refused("BaseOutsideBounds"); }
TEST(ScenarioRefusal, TaskOutsideBoundsNamesPointAndBounds) { expect_refused("TaskOutsideBounds"); }
TEST(ScenarioRefusal, BaseInsideOnlyTheInflatedObstacleIsRefused) { expect_refused("BaseInsideInflatedObstacle"); }
TEST(ScenarioRefusal, NoVehiclesWhenEveryCountIsZero) { expect_refused("NoVehicles"); }
TEST(ScenarioRefusal, EmptyFleetHasNoVehicleTypes) { expect_refused("EmptyFleet"); }
TEST(ScenarioRefusal, DemandExceedingEveryPayloadNamesTheTask) { expect_refused("DemandExceedsEveryPayload"); }
TEST(ScenarioRefusal, NegativePriorityMustBeNonNegative) { expect_refused("NegativePriority"); }
TEST(ScenarioRefusal, ZeroDeadlineMustBePositive) { expect_refused("ZeroDeadline"); }
TEST(ScenarioRefusal, NegativeReleaseMustBeNonNegative) { expect_refused("NegativeRelease"); }
TEST(ScenarioRefusal, ReleaseAfterTheDeadlineNamesBoth) { expect_refused("ReleaseAfterDeadline"); }
TEST(ScenarioRefusal, FractionalSortiesMustBeAnInteger) { expect_refused("FractionalSorties"); }
TEST(ScenarioRefusal, ZeroSortiesIsOutOfRange) { expect_refused("ZeroSorties"); }
TEST(ScenarioRefusal, NegativeTurnaroundMustBeNonNegative) { expect_refused("NegativeTurnaround"); }
TEST(ScenarioRefusal, SpareSuppliesMustBeABoolean) { expect_refused("SpareSuppliesNotABoolean"); }

TEST(ScenarioMissionFields, SpareSuppliesAreReadWrittenOnlyWhereSetAndReadAgain) {
  Instance::Data d = read_scenario(testing::test_data("validation/MissionScenario.json")).data();
  EXPECT_FALSE(d.vehicle_types[0].spare_supplies);
  EXPECT_EQ(scenario_to_json(Instance(d)).find("spare_supplies"), std::string::npos);
  d.vehicle_types[0].spare_supplies = true;
  const std::string json = scenario_to_json(Instance(d));
  EXPECT_NE(json.find("\"spare_supplies\": true"), std::string::npos) << json;
  const Instance again = parse_scenario(json, "again.json");
  EXPECT_TRUE(again.vehicle_types()[0].spare_supplies);
  for (std::size_t k = 1; k < again.vehicle_types().size(); ++k) EXPECT_FALSE(again.vehicle_types()[k].spare_supplies);
}

TEST(ScenarioMissionFields, ReadWriteAndReadAgainKeepThem) {
  const Instance first = read_scenario(testing::test_data("validation/MissionScenario.json"));
  EXPECT_DOUBLE_EQ(first.tasks()[3].priority, 9.0);
  EXPECT_DOUBLE_EQ(first.tasks()[2].deadline_s, 400.0);
  EXPECT_FALSE(first.tasks()[0].has_deadline());
  EXPECT_EQ(first.vehicle_types()[0].sorties, 3);
  EXPECT_DOUBLE_EQ(first.vehicle_types()[0].turnaround_s, 60.0);
  const Instance again = parse_scenario(scenario_to_json(first), "again.json");
  for (std::size_t k = 0; k < first.num_tasks(); ++k) {
    EXPECT_EQ(again.tasks()[k].priority, first.tasks()[k].priority);
    EXPECT_EQ(again.tasks()[k].deadline_s, first.tasks()[k].deadline_s);
  }
  EXPECT_EQ(again.vehicle_types()[0].sorties, 3);
  EXPECT_EQ(again.vehicle_types()[0].turnaround_s, 60.0);
}

TEST(ScenarioMissionFields, AReleaseIsReadWrittenAndReadAgain) {
  Instance::Data d = read_scenario(testing::test_data("validation/MissionScenario.json")).data();
  d.tasks[1].release_s = 120.0;
  const Instance first(d);
  EXPECT_TRUE(first.has_release_times());
  const std::string json = scenario_to_json(first);
  EXPECT_NE(json.find("\"release\": 120"), std::string::npos) << json;
  const Instance again = parse_scenario(json, "again.json");
  EXPECT_EQ(again.tasks()[1].release_s, 120.0);
  EXPECT_FALSE(again.tasks()[0].has_release());
}

TEST(ScenarioMissionFields, AScenarioOfThePapersModelIsWrittenWithoutThem) {
  const std::string json = scenario_to_json(read_scenario(scenario_fixture("Valid")));
  for (const char* key : {"priority", "deadline", "release", "sorties", "turnaround", "spare_supplies"}) EXPECT_EQ(json.find(key), std::string::npos) << key;
}

// A fixture added to the folder without an entry in the table would go untested.
TEST(ScenarioRefusal, EveryFixtureOtherThanValidIsListed) {
  std::set<std::string> listed;
  for (const auto& r : scenario_refusals) listed.emplace(r.fixture);
  std::set<std::string> on_disk;
  for (const auto& entry : std::filesystem::directory_iterator(testing::test_data("scenarios"))) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() == ".json" && !stem.starts_with("Valid")) on_disk.insert(stem);
  }
  EXPECT_EQ(on_disk, listed);
}

TEST(ScenarioRefusal, MissingFileNamesThePath) {
  const auto path = testing::test_data("scenarios/DoesNotExist.json");
  try {
    read_scenario(path);
    FAIL() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": cannot open"), std::string::npos) << e.what();
  }
}

TEST(ScenarioRefusal, TopLevelArrayIsNotAnObject) {
  try {
    parse_scenario("[1, 2]", "inline.json");
    FAIL() << "an array was accepted as a scenario";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "inline.json: (top level): expected an object, got array");
  }
}

TEST(ScenarioReader, ValidFixtureLoadsEveryField) {
  const Instance s = read_scenario(scenario_fixture("Valid"));
  EXPECT_EQ(s.name(), "valid");
  EXPECT_EQ(s.bounds(), (geometry::Box{{-1000, -1000}, {1000, 1000}}));
  EXPECT_EQ(s.base(), (Point{0, 0}));
  EXPECT_DOUBLE_EQ(s.safety_distance_m(), 10.0);
  ASSERT_EQ(s.obstacles().size(), 2u);
  EXPECT_EQ(s.obstacles()[0].center, (Point{500, 500}));
  EXPECT_DOUBLE_EQ(s.obstacles()[0].radius_m, 100.0);
  EXPECT_EQ(s.obstacles()[0].blocks, Blocks::all);
  EXPECT_EQ(s.obstacles()[1].blocks, Blocks::ground);
  ASSERT_EQ(s.num_tasks(), 3u);
  EXPECT_EQ(s.tasks()[1].id, "T2");
  EXPECT_EQ(s.tasks()[1].position, (Point{600, 0}));
  EXPECT_DOUBLE_EQ(s.tasks()[1].demand_kg, 3.0);
  EXPECT_DOUBLE_EQ(s.tasks()[1].service_time_s, 30.0);
  ASSERT_EQ(s.vehicle_types().size(), 2u);
  const VehicleType& ugv = s.vehicle_types()[1];
  EXPECT_EQ(ugv.name, "ugv");
  EXPECT_EQ(ugv.kind, VehicleKind::ground);
  EXPECT_EQ(ugv.count, 1);
  EXPECT_DOUBLE_EQ(ugv.speed_mps, 5.0);
  EXPECT_DOUBLE_EQ(ugv.range_m, 8000.0);
  EXPECT_DOUBLE_EQ(ugv.payload_kg, 50.0);
  EXPECT_DOUBLE_EQ(ugv.energy_per_meter, 1.5);
  EXPECT_FALSE(s.fixed_distances().has_value());
}

TEST(ScenarioReader, VehiclesAreNamedTypeDashKInFileOrder) {
  const Instance s = read_scenario(scenario_fixture("Valid"));
  ASSERT_EQ(s.vehicles().size(), 3u);
  EXPECT_EQ(s.vehicles()[0].name, "uav-1");
  EXPECT_EQ(s.vehicles()[1].name, "uav-2");
  EXPECT_EQ(s.vehicles()[2].name, "ugv-1");
  EXPECT_EQ(s.vehicles()[2].type, 1u);
  EXPECT_EQ(s.vehicle_index("ugv-1"), 2u);
  EXPECT_FALSE(s.vehicle_index("ugv-2").has_value());
}

TEST(ScenarioReader, OptionalFieldsTakeTheDocumentedDefaults) {
  const Instance s = parse_scenario(R"({
    "bounds": [[0, 0], [100, 100]], "base": [50, 50],
    "obstacles": [{"center": [10, 10], "radius": 5}],
    "tasks": [{"id": "A", "position": [60, 60]}],
    "vehicle_types": [{"name": "u", "kind": "air", "count": 1, "speed": 2, "range": 1000, "payload": 1}]
  })", "dir/defaults.json");
  EXPECT_EQ(s.name(), "defaults");  // the file's stem
  EXPECT_DOUBLE_EQ(s.safety_distance_m(), 0.0);
  EXPECT_EQ(s.obstacles()[0].blocks, Blocks::all);
  EXPECT_DOUBLE_EQ(s.tasks()[0].demand_kg, 0.0);
  EXPECT_DOUBLE_EQ(s.tasks()[0].service_time_s, 0.0);
  EXPECT_DOUBLE_EQ(s.vehicle_types()[0].energy_per_meter, 1.0);
  EXPECT_DOUBLE_EQ(s.vehicle_types()[0].min_turn_radius_m, 0.0);
}

TEST(ScenarioReader, PointOnTheInflatedBoundaryIsAllowed) {
  // 110 m from the centre of a 100 m obstacle with a 10 m safety distance: touching, not inside.
  EXPECT_NO_THROW(parse_scenario(R"({
    "bounds": [[-500, -500], [500, 500]], "base": [0, 0], "safety_distance": 10,
    "obstacles": [{"center": [0, 110], "radius": 100}],
    "tasks": [],
    "vehicle_types": [{"name": "u", "kind": "air", "count": 1, "speed": 2, "range": 1000, "payload": 1}]
  })", "boundary.json"));
}

TEST(ScenarioWriter, WrittenScenarioReadsBackToTheSameJson) {
  const Instance s = read_scenario(scenario_fixture("Valid"));
  const std::string json = scenario_to_json(s);
  const Instance again = parse_scenario(json, "written.json");
  EXPECT_EQ(scenario_to_json(again), json);
  EXPECT_EQ(again.name(), s.name());
}

TEST(ScenarioWriter, FieldsAppearInTheDocumentedOrder) {
  const std::string json = scenario_to_json(read_scenario(scenario_fixture("Valid")));
  std::size_t at = 0;
  for (const char* key : {"\"name\"", "\"bounds\"", "\"base\"", "\"safety_distance\"", "\"obstacles\"", "\"tasks\"",
                          "\"vehicle_types\""}) {
    const std::size_t found = json.find(key, at);
    ASSERT_NE(found, std::string::npos) << key;
    at = found;
  }
}

TEST(LoadInstance, JsonGoesToTheScenarioReaderAndVrpToTheBenchmarkReader) {
  EXPECT_FALSE(load_instance(scenario_fixture("Valid")).fixed_distances().has_value());
  const Instance vrp = load_instance(testing::benchmark_file("cvrp/P-n16-k8.vrp"));
  ASSERT_TRUE(vrp.fixed_distances().has_value());
  EXPECT_EQ(vrp.fixed_distances()->convention, "rounded");
}

}  // namespace
}  // namespace rescueplan
