#pragma once
// The inputs of the replanning tests that need no planner: the 15-task mission scenario and events on it.
// Kept apart from replanning_fixture.h (which plans) so that the events and route-clock tests link the
// formulation alone and run under the sanitizers (docs/testing.md).

#include <string>

#include "formulation/mission_events.h"
#include "formulation/scenario_io.h"

namespace rescueplan::replanning::testing {

inline std::string data_path(const std::string& relative) { return std::string(RESCUEPLAN_TEST_DATA_DIR) + "/" + relative; }

inline const Instance& mission15() {
  static const Instance instance = read_scenario(data_path("mission/mission-15.json"));
  return instance;
}

// The same scenario with every vehicle type leaving the base with its whole payload (spare_supplies).
inline const Instance& mission15_spare() {
  static const Instance instance = [] {
    Instance::Data d = mission15().data();
    for (VehicleType& t : d.vehicle_types) t.spare_supplies = true;
    return Instance(std::move(d));
  }();
  return instance;
}

inline MissionEvents events(const std::string& json) { return parse_events(json, "events.json", mission15()); }

}  // namespace rescueplan::replanning::testing
