#pragma once
// Mission files for ground control stations, one per vehicle sortie (interchange/mission_items.h):
// QGroundControl's JSON .plan and the plain-text QGC WPL 110 that ArduPilot's Mission Planner and MAVProxy
// read.

#include <string>
#include <vector>

#include "interchange/mission_items.h"

namespace rescueplan::interchange {

struct MissionFile {
  std::string name;  // a plain file name, no folder
  std::string content;
};

// QGroundControl plan files (https://docs.qgroundcontrol.com/master/en/qgc-dev-guide/file_formats/plan.html):
// "fileType": "Plan", "version": 1, a version 2 "mission" of SimpleItems with the base as
// "plannedHomePosition", the obstacles that block the vehicle as "geoFence" exclusion circles, no rally
// points. ArduPilot firmware (firmwareType 3, MAV_AUTOPILOT_ARDUPILOTMEGA); vehicleType 2
// (MAV_TYPE_QUADROTOR) for air vehicles, 10 (MAV_TYPE_GROUND_ROVER) for ground ones.
std::vector<MissionFile> qgc_plan_files(const std::vector<Mission>& missions);

// QGC WPL 110 files (https://mavlink.io/en/file_formats/): a header line, then one tab-separated line per
// item: INDEX CURRENT_WP COORD_FRAME COMMAND PARAM1..PARAM4 LATITUDE LONGITUDE ALTITUDE AUTOCONTINUE. Item 0 is
// the home position (MAV_FRAME_GLOBAL, as ArduPilot writes it); a waypoint's unset yaw is written 0, which
// ArduPilot ignores.
std::vector<MissionFile> waypoint_files(const std::vector<Mission>& missions);

}  // namespace rescueplan::interchange
