#pragma once
// The georeferenced scenario and solved plan that the export tests share (tests/data/interchange/):
// lisbon-scenario.json was imported from lisbon.geojson with fleet.json, lisbon-plan.json solved from it
// (`rescueplan solve`, seed 1), so that the tests need no solver.

#include <string>

#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"

namespace rescueplan::interchange::testing {

inline const std::string data_dir = RESCUEPLAN_TEST_DATA_DIR "/interchange/";

inline const Instance& lisbon() {
  static const Instance instance = read_scenario(data_dir + "lisbon-scenario.json");
  return instance;
}

inline const Plan& lisbon_plan() {
  static const Plan plan = read_plan(data_dir + "lisbon-plan.json");
  return plan;
}

}  // namespace rescueplan::interchange::testing
