#pragma once
// The scenario fixtures of tests/data/scenarios/ that must be refused, each with the JSON field and the
// problem its message names. Shared by the reader's tests and the `rescueplan check` tests.

#include <array>
#include <ostream>
#include <string_view>

namespace rescueplan::testing {

struct ScenarioRefusal {
  std::string_view fixture;  // tests/data/scenarios/<fixture>.json
  std::string_view field;    // the JSON path the message names; empty when the message names none
  std::string_view problem;  // a substring of the problem after "<file>: <field>: "
};

inline void PrintTo(const ScenarioRefusal& r, std::ostream* os) { *os << r.fixture; }

inline constexpr std::array scenario_refusals{
    ScenarioRefusal{"TaskInsideObstacle", "tasks[1].position", "inside obstacle 0 (inflated radius 110 m)"},
    ScenarioRefusal{"NegativeRadius", "obstacles[0].radius", "must be > 0, got -100"},
    ScenarioRefusal{"MissingTasks", "tasks", "required field is missing"},
    ScenarioRefusal{"MalformedJson", "tasks[1]", "malformed JSON"},
    ScenarioRefusal{"WrongTypeSpeed", "vehicle_types[0].speed", "expected a number, got string"},
    ScenarioRefusal{"NonFiniteNumber", "tasks[0].demand", "number overflow parsing '1e999'"},
    ScenarioRefusal{"ZeroSpeed", "vehicle_types[1].speed", "must be > 0, got 0"},
    ScenarioRefusal{"ZeroRange", "vehicle_types[0].range", "must be > 0, got 0"},
    ScenarioRefusal{"NegativeDemand", "tasks[2].demand", "must be >= 0, got -1"},
    ScenarioRefusal{"NegativePayload", "vehicle_types[0].payload", "must be >= 0, got -5"},
    ScenarioRefusal{"NegativeServiceTime", "tasks[0].service_time", "must be >= 0, got -10"},
    ScenarioRefusal{"NegativeSafetyDistance", "safety_distance", "must be >= 0, got -5"},
    ScenarioRefusal{"NegativeCount", "vehicle_types[1].count", "must be between 0 and 1000"},
    ScenarioRefusal{"UnknownBlocks", "obstacles[1].blocks", "unknown value \"water\""},
    ScenarioRefusal{"UnknownKind", "vehicle_types[0].kind", "unknown value \"sea\""},
    ScenarioRefusal{"DuplicateTaskId", "tasks[2].id", "duplicate task id \"T1\""},
    ScenarioRefusal{"DuplicateTypeName", "vehicle_types[1].name", "duplicate type name \"uav\""},
    ScenarioRefusal{"BaseOutsideBounds", "base", "(2000, 0) is outside bounds"},
    ScenarioRefusal{"TaskOutsideBounds", "tasks[0].position", "(300, 1400) is outside bounds"},
    ScenarioRefusal{"BaseInsideInflatedObstacle", "base", "inside obstacle 0 (inflated radius 110 m)"},
    ScenarioRefusal{"NoVehicles", "vehicle_types", "no vehicles at all: every count is 0"},
    ScenarioRefusal{"EmptyFleet", "vehicle_types", "no vehicle types: the fleet is empty"},
    ScenarioRefusal{"DemandExceedsEveryPayload", "tasks[2].demand", "60 kg exceeds the payload of every vehicle type"},
    // The medical mission fields (docs/formats.md).
    ScenarioRefusal{"NegativePriority", "tasks[1].priority", "must be >= 0, got -1"},
    ScenarioRefusal{"ZeroDeadline", "tasks[0].deadline", "must be > 0, got 0"},
    ScenarioRefusal{"NegativeRelease", "tasks[1].release", "must be >= 0, got -5"},
    ScenarioRefusal{"ReleaseAfterDeadline", "tasks[1].release", "500 s is after the task's deadline, 400 s"},
    ScenarioRefusal{"FractionalSorties", "vehicle_types[0].sorties", "expected an integer, got 2.5"},
    ScenarioRefusal{"ZeroSorties", "vehicle_types[1].sorties", "must be an integer between 1 and 1000, got 0"},
    ScenarioRefusal{"NegativeTurnaround", "vehicle_types[0].turnaround", "must be >= 0, got -30"},
    ScenarioRefusal{"SpareSuppliesNotABoolean", "vehicle_types[1].spare_supplies", "expected true or false, got \"yes\""},
    // Hostile inputs (docs/robustness.md).
    ScenarioRefusal{"DuplicateKeyRadius", "obstacles[0].radius", "duplicate key"},
    ScenarioRefusal{"DuplicateKeyTasks", "tasks", "duplicate key"},
    ScenarioRefusal{"LongDuplicateTaskId", "tasks[1].id", "more characters)"},
    ScenarioRefusal{"DenormalSpeed", "vehicle_types[0].speed", "below the least speed of 1e-06 m/s"},
    ScenarioRefusal{"HugeCoordinate", "bounds", "coordinates must be within +-1e+09 m"},
    ScenarioRefusal{"CountOverFleetLimit", "vehicle_types[0].count", "must be between 0 and 1000, got 1001"},
    ScenarioRefusal{"TotalFleetOverLimit", "vehicle_types", "1200 vehicles in all, more than the limit of 1000"},
};

}  // namespace rescueplan::testing
