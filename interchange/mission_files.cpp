#include "interchange/mission_files.h"

#include <cmath>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "interchange/plan_geometry.h"

namespace rescueplan::interchange {
namespace {

using ojson = nlohmann::ordered_json;

constexpr int mav_autopilot_ardupilotmega = 3;
constexpr int mav_type_quadrotor = 2;
constexpr int mav_type_ground_rover = 10;
constexpr int altitude_mode_relative = 1;  // QGC's AltitudeMode: relative to home

// Positions in mission files keep 8 decimals (about 1 mm): a waypoint is flown, not drawn.
double mission_degrees(double degrees) {
  const double r = std::round(degrees * 1e8) / 1e8;
  return r == 0.0 ? 0.0 : r;
}

ojson param(double v) { return std::isnan(v) ? ojson(nullptr) : ojson(v); }

ojson plan_item(const MissionItem& item, int jump_id) {
  const bool positioned = item.command != mav_cmd_nav_return_to_launch;
  ojson params = ojson::array();
  for (double p : item.params) params.push_back(param(p));
  params.push_back(positioned ? mission_degrees(item.lat_deg) : 0.0);
  params.push_back(positioned ? mission_degrees(item.lon_deg) : 0.0);
  params.push_back(positioned ? item.altitude_m : 0.0);
  ojson j = ojson::object();
  if (positioned) {
    j["AMSLAltAboveTerrain"] = nullptr;
    j["Altitude"] = item.altitude_m;
    j["AltitudeMode"] = altitude_mode_relative;
  }
  j["autoContinue"] = true;
  j["command"] = item.command;
  j["doJumpId"] = jump_id;
  j["frame"] = item.frame;
  j["params"] = params;
  j["type"] = "SimpleItem";
  return j;
}

// File names unique within the folder even when two vehicle names sanitise alike.
std::vector<std::string> unique_names(const std::vector<Mission>& missions, const std::string& extension) {
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const Mission& m : missions) {
    const std::string first = mission_file_name(m, extension);
    const std::string stem = first.substr(0, first.size() - extension.size() - 1);
    std::string name = first;
    for (int k = 2; taken.count(name); ++k) name = fmt::format("{}-{}.{}", stem, k, extension);
    taken.insert(name);
    names.push_back(name);
  }
  return names;
}

}  // namespace

std::vector<MissionFile> qgc_plan_files(const std::vector<Mission>& missions) {
  const std::vector<std::string> names = unique_names(missions, "plan");
  std::vector<MissionFile> files;
  for (std::size_t k = 0; k < missions.size(); ++k) {
    const Mission& m = missions[k];
    ojson items = ojson::array();
    for (std::size_t i = 0; i < m.items.size(); ++i) items.push_back(plan_item(m.items[i], static_cast<int>(i + 1)));
    ojson circles = ojson::array();
    for (const FenceCircle& c : m.fence)
      circles.push_back({{"circle", {{"center", ojson::array({mission_degrees(c.center.lat_deg),
                                                                mission_degrees(c.center.lon_deg)})},
                                     {"radius", c.radius_m}}},
                         {"inclusion", false},
                         {"version", 1}});
    ojson root = ojson::object();
    root["fileType"] = "Plan";
    root["geoFence"] = {{"circles", circles}, {"polygons", ojson::array()}, {"version", 2}};
    // The format describes this as the ground station that wrote the file; the value QGroundControl writes
    // is kept so that tools which expect a QGroundControl plan take it as one.
    root["groundStation"] = "QGroundControl";
    root["mission"] = {{"cruiseSpeed", m.speed_mps},
                       {"firmwareType", mav_autopilot_ardupilotmega},
                       {"globalPlanAltitudeMode", altitude_mode_relative},
                       {"hoverSpeed", m.speed_mps},
                       {"items", items},
                       {"plannedHomePosition", ojson::array({mission_degrees(m.home.lat_deg),
                                                             mission_degrees(m.home.lon_deg), 0.0})},
                       {"vehicleType", m.kind == VehicleKind::air ? mav_type_quadrotor : mav_type_ground_rover},
                       {"version", 2}};
    root["rallyPoints"] = {{"points", ojson::array()}, {"version", 2}};
    root["version"] = 1;
    files.push_back({names[k], root.dump(4) + "\n"});
  }
  return files;
}

std::vector<MissionFile> waypoint_files(const std::vector<Mission>& missions) {
  const std::vector<std::string> names = unique_names(missions, "waypoints");
  std::vector<MissionFile> files;
  for (std::size_t k = 0; k < missions.size(); ++k) {
    const Mission& m = missions[k];
    std::string text = "QGC WPL 110\n";
    text += fmt::format("0\t1\t{}\t{}\t0\t0\t0\t0\t{:.8f}\t{:.8f}\t0\t1\n", mav_frame_global, mav_cmd_nav_waypoint,
                        mission_degrees(m.home.lat_deg), mission_degrees(m.home.lon_deg));
    for (std::size_t i = 0; i < m.items.size(); ++i) {
      const MissionItem& item = m.items[i];
      const bool positioned = item.command != mav_cmd_nav_return_to_launch;
      auto p = [](double v) { return std::isnan(v) ? std::string("0") : fmt::format("{}", v); };
      text += fmt::format("{}\t0\t{}\t{}\t{}\t{}\t{}\t{}\t{:.8f}\t{:.8f}\t{}\t1\n", i + 1, item.frame, item.command,
                          p(item.params[0]), p(item.params[1]), p(item.params[2]), p(item.params[3]),
                          positioned ? mission_degrees(item.lat_deg) : 0.0,
                          positioned ? mission_degrees(item.lon_deg) : 0.0, positioned ? p(item.altitude_m) : "0");
    }
    files.push_back({names[k], text});
  }
  return files;
}

}  // namespace rescueplan::interchange
