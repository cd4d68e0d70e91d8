#pragma once
// The viewer's fixtures: tests/data/viewer/mission.json (15 tasks with priorities, deadlines and service
// times, UAVs and UGVs flying several sorties with turnarounds, both kinds of obstacle) and two plans that
// `rescueplan solve` made of it: plan-speed.json without a speed profile (timed at cruise speed) and
// plan-times.json with one (`times`).

#include <filesystem>
#include <string>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"

namespace rescueplan::viewer_testing {

inline std::filesystem::path viewer_data(const std::string& name) {
  return std::filesystem::path(RESCUEPLAN_TEST_DATA_DIR) / "viewer" / name;
}
inline Instance mission() { return read_scenario(viewer_data("mission.json")); }
inline Plan speed_plan() { return read_plan(viewer_data("plan-speed.json")); }
inline Plan times_plan() { return read_plan(viewer_data("plan-times.json")); }

}  // namespace rescueplan::viewer_testing
