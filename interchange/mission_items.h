#pragma once
// The MAVLink mission that flies (or drives) one sortie of a plan, shared by the QGroundControl .plan and
// the QGC WPL 110 writers. Command and frame numbers are MAVLink's common message set
// (https://mavlink.io/en/messages/common.html): MAV_CMD_NAV_WAYPOINT 16, MAV_CMD_NAV_RETURN_TO_LAUNCH 20,
// MAV_CMD_NAV_TAKEOFF 22; MAV_FRAME_GLOBAL 0, MAV_FRAME_MISSION 2, MAV_FRAME_GLOBAL_RELATIVE_ALT 3.

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "interchange/georeference.h"

namespace rescueplan::interchange {

inline constexpr int mav_cmd_nav_waypoint = 16;
inline constexpr int mav_cmd_nav_return_to_launch = 20;
inline constexpr int mav_cmd_nav_takeoff = 22;
inline constexpr int mav_frame_global = 0;
inline constexpr int mav_frame_mission = 2;
inline constexpr int mav_frame_global_relative_alt = 3;

struct MissionOptions {
  double altitude_m = 60.0;   // above home, for air vehicles; ground vehicles drive at 0
  double tolerance_m = 5.0;   // how far the thinned path may deviate from the plan's (clearance always kept)
};

struct MissionItem {
  int command = mav_cmd_nav_waypoint;
  int frame = mav_frame_global_relative_alt;
  // param1..4; NaN means "unchanged" (the yaw of a waypoint), written as null in a .plan.
  std::array<double, 4> params{0.0, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN()};
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double altitude_m = 0.0;
};

// A no-go circle of a geofence.
struct FenceCircle {
  LatLon center;
  double radius_m = 0.0;
};

// One mission of one vehicle: a sortie of its route.
struct Mission {
  std::string vehicle;
  int sortie = 1;         // 1-based
  int sorties = 1;        // how many the route has
  VehicleKind kind = VehicleKind::air;
  double speed_mps = 0.0;
  LatLon home;
  std::vector<MissionItem> items;
  // The obstacles that block this vehicle, at their own radius: the fence marks the hazard, the plan keeps
  // the safety distance from it.
  std::vector<FenceCircle> fence;
};

// The missions of every route with a path, in plan order, each sortie its own (a vehicle lands at the base
// between two sorties for a battery swap or reload, which one uploaded mission cannot hold): for an air
// vehicle a takeoff to `altitude_m` at the base; a waypoint at every vertex of the sortie's path after the
// first, thinned (interchange/path_thinning.h) against the discs that block the vehicle, the tasks held
// for their service time (param1); then return to launch. Ground vehicles have no takeoff and altitude 0.
std::vector<Mission> plan_missions(const Instance& instance, const Plan& plan, const Georeference& geo,
                                   const MissionOptions& options);

// A file name for the mission: "<vehicle>.<extension>", or "<vehicle>-sortie-<k>.<extension>" when the route
// has several sorties; characters other than letters, digits, '.', '-' and '_' become '_'.
std::string mission_file_name(const Mission& mission, const std::string& extension);

}  // namespace rescueplan::interchange
