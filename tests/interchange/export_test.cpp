// Each export checked against its published format description, the checks written from those texts:
// - GeoJSON: RFC 7946 (https://www.rfc-editor.org/rfc/rfc7946): 3.1.1 positions [longitude, latitude],
//   3.1.6 linear rings closed with four or more positions, exterior rings counterclockwise; 4 no "crs";
//   3.2 Feature objects with "geometry" and "properties"; 3.3 a FeatureCollection's "features" array.
// - KML 2.2 (OGC 07-147r2): the namespace http://www.opengis.net/kml/2.2, <coordinates> as
//   "longitude,latitude[,altitude]" tuples.
// - QGroundControl plan file (https://docs.qgroundcontrol.com/master/en/qgc-dev-guide/file_formats/plan.html):
//   "fileType": "Plan", "version": 1, "groundStation", "mission" (version 2, firmwareType, vehicleType,
//   cruiseSpeed, hoverSpeed, plannedHomePosition [lat, lon, alt], items of "type": "SimpleItem" with
//   autoContinue, command, doJumpId, frame, params[7]), "geoFence" (version 2, circles of
//   {"circle": {"center": [lat, lon], "radius"}, "inclusion", "version": 1}, polygons), "rallyPoints"
//   (version 2, points).
// - QGC WPL 110 (https://mavlink.io/en/file_formats/): the header "QGC WPL 110", then tab-separated
//   <INDEX> <CURRENT WP> <COORD FRAME> <COMMAND> <PARAM1..4> <LATITUDE> <LONGITUDE> <ALTITUDE> <AUTOCONTINUE>.
// - MAVLink common messages (https://mavlink.io/en/messages/common.html): MAV_CMD_NAV_WAYPOINT 16,
//   MAV_CMD_NAV_RETURN_TO_LAUNCH 20, MAV_CMD_NAV_TAKEOFF 22; MAV_FRAME_GLOBAL 0, MAV_FRAME_MISSION 2,
//   MAV_FRAME_GLOBAL_RELATIVE_ALT 3.

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "geometry/clearance.h"
#include "interchange/geojson_export.h"
#include "interchange/kml_export.h"
#include "interchange/mission_files.h"
#include "interchange/plan_geometry.h"
#include "tests/interchange/interchange_fixtures.h"

namespace rescueplan::interchange {
namespace {

using nlohmann::json;
using testing::lisbon;
using testing::lisbon_plan;

const Georeference& geo() {
  static const Georeference g(*lisbon().origin());
  return g;
}

// At most 7 decimals: the value times 1e7 is an integer to the precision of a double.
bool at_most_seven_decimals(double v) { return std::abs(v * 1e7 - std::round(v * 1e7)) < 1e-3; }

void expect_position(const json& p) {
  ASSERT_TRUE(p.is_array());
  ASSERT_EQ(p.size(), 2u);
  const double lon = p[0].get<double>(), lat = p[1].get<double>();
  // Lisbon: longitude about -9.1, latitude about 38.7. Swapped, they would be caught here.
  EXPECT_NEAR(lon, -9.14, 0.2);
  EXPECT_NEAR(lat, 38.72, 0.2);
  EXPECT_TRUE(at_most_seven_decimals(lon) && at_most_seven_decimals(lat)) << p.dump();
}

double signed_area_deg2(const json& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    twice += ring[i][0].get<double>() * ring[i + 1][1].get<double>() - ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  return twice / 2.0;
}

TEST(GeojsonExport, FollowsRfc7946) {
  const json root = json::parse(geojson_export(lisbon(), lisbon_plan(), geo()));
  EXPECT_EQ(root["type"], "FeatureCollection");
  EXPECT_FALSE(root.contains("crs"));
  ASSERT_TRUE(root["features"].is_array());
  std::map<std::string, int> roles;
  for (const json& f : root["features"]) {
    EXPECT_EQ(f["type"], "Feature");
    ASSERT_TRUE(f["properties"].is_object());
    ++roles[f["properties"]["role"].get<std::string>()];
    const json& g = f["geometry"];
    const std::string type = g["type"];
    if (type == "Point") {
      expect_position(g["coordinates"]);
    } else if (type == "LineString") {
      ASSERT_GE(g["coordinates"].size(), 2u);
      for (const json& p : g["coordinates"]) expect_position(p);
    } else if (type == "Polygon") {
      const json& ring = g["coordinates"][0];
      ASSERT_GE(ring.size(), 4u);
      EXPECT_EQ(ring.front(), ring.back());
      for (const json& p : ring) expect_position(p);
      EXPECT_GT(signed_area_deg2(ring), 0.0) << "exterior rings are counterclockwise";
    } else {
      ADD_FAILURE() << "unexpected geometry " << type;
    }
  }
  EXPECT_EQ(roles["bounds"], 1);
  EXPECT_EQ(roles["base"], 1);
  EXPECT_EQ(roles["task"], static_cast<int>(lisbon().num_tasks()));
  EXPECT_EQ(roles["obstacle"], static_cast<int>(lisbon().obstacles().size()));
  int routes = 0;
  for (const Route& r : lisbon_plan().routes) routes += r.path.size() >= 2;
  EXPECT_EQ(roles["route"], routes);
}

TEST(GeojsonExport, RoutesCarryTheirFiguresAndTasksTheirArrivals) {
  const json root = json::parse(geojson_export(lisbon(), lisbon_plan(), geo()));
  for (const json& f : root["features"]) {
    const json& p = f["properties"];
    if (p["role"] == "route") {
      for (const char* key : {"vehicle", "tasks", "distance", "duration"}) EXPECT_TRUE(p.contains(key)) << key;
      EXPECT_EQ(f["geometry"]["type"], "LineString");
    }
    if (p["role"] == "task") {
      EXPECT_TRUE(p.contains("arrival")) << p.dump();
      EXPECT_TRUE(p.contains("vehicle")) << p.dump();
    }
    if (p["role"] == "obstacle") {
      EXPECT_EQ(f["geometry"]["coordinates"][0].size(), static_cast<std::size_t>(circle_sides + 1));
    }
  }
}

TEST(GeojsonExport, SortiesAreTheirOwnLineStrings) {
  const json root = json::parse(geojson_export(lisbon(), lisbon_plan(), geo()));
  std::size_t expected = 0;
  for (const Route& r : lisbon_plan().routes)
    if (sorties_of(r).size() > 1) expected += sorties_of(r).size();
  std::size_t sorties = 0;
  for (const json& f : root["features"]) sorties += f["properties"]["role"] == "sortie";
  EXPECT_EQ(sorties, expected);
}

// --- KML --------------------------------------------------------------------------------------------------

TEST(KmlExport, IsKml22WithAFolderPerVehicle) {
  const std::string text = kml_export(lisbon(), lisbon_plan(), geo());
  xmlDoc* doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), "export.kml", nullptr, XML_PARSE_NONET);
  ASSERT_NE(doc, nullptr) << "not well-formed XML";
  const xmlNode* root = xmlDocGetRootElement(doc);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "kml");
  ASSERT_NE(root->ns, nullptr);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->ns->href), "http://www.opengis.net/kml/2.2");
  std::set<std::string> folders;
  std::size_t coordinates = 0;
  std::function<void(const xmlNode*, bool)> walk = [&](const xmlNode* n, bool in_folder) {
    for (; n; n = n->next) {
      if (n->type != XML_ELEMENT_NODE) continue;
      const std::string name = reinterpret_cast<const char*>(n->name);
      if (name == "Folder") {
        for (const xmlNode* c = n->children; c; c = c->next)
          if (c->type == XML_ELEMENT_NODE && std::string(reinterpret_cast<const char*>(c->name)) == "name") {
            xmlChar* t = xmlNodeGetContent(c);
            folders.insert(reinterpret_cast<const char*>(t));
            xmlFree(t);
          }
      }
      if (name == "coordinates") {
        xmlChar* t = xmlNodeGetContent(n);
        std::istringstream tuples(reinterpret_cast<const char*>(t));
        xmlFree(t);
        std::string tuple;
        while (tuples >> tuple) {
          double lon = 0, lat = 0, alt = 0;
          char c1 = 0, c2 = 0;
          std::istringstream one(tuple);
          one >> lon >> c1 >> lat >> c2 >> alt;
          EXPECT_TRUE(one && c1 == ',' && c2 == ',') << tuple;
          EXPECT_NEAR(lon, -9.14, 0.2);
          EXPECT_NEAR(lat, 38.72, 0.2);
          ++coordinates;
        }
      }
      walk(n->children, in_folder || name == "Folder");
    }
  };
  walk(root, false);
  xmlFreeDoc(doc);
  EXPECT_TRUE(folders.count("Scenario"));
  for (const Route& r : lisbon_plan().routes)
    if (r.path.size() >= 2) {
      EXPECT_TRUE(folders.count(r.vehicle)) << r.vehicle;
    }
  EXPECT_GT(coordinates, 0u);
}

// --- QGroundControl .plan -------------------------------------------------------------------------------

std::vector<Mission> missions(double altitude = 60.0) {
  MissionOptions options;
  options.altitude_m = altitude;
  return plan_missions(lisbon(), lisbon_plan(), geo(), options);
}

void expect_plan_file(const json& plan, const Mission& m) {
  EXPECT_EQ(plan["fileType"], "Plan");
  EXPECT_EQ(plan["version"], 1);
  EXPECT_TRUE(plan["groundStation"].is_string());
  const json& mission = plan["mission"];
  EXPECT_EQ(mission["version"], 2);
  EXPECT_TRUE(mission["firmwareType"].is_number_integer());
  EXPECT_EQ(mission["vehicleType"], m.kind == VehicleKind::air ? 2 : 10);
  EXPECT_TRUE(mission["cruiseSpeed"].is_number());
  EXPECT_TRUE(mission["hoverSpeed"].is_number());
  ASSERT_EQ(mission["plannedHomePosition"].size(), 3u);
  EXPECT_NEAR(mission["plannedHomePosition"][0].get<double>(), lisbon().origin()->lat_deg, 1e-6);  // lat first
  EXPECT_NEAR(mission["plannedHomePosition"][1].get<double>(), lisbon().origin()->lon_deg, 1e-6);
  const json& items = mission["items"];
  ASSERT_GE(items.size(), 2u);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const json& item = items[i];
    EXPECT_EQ(item["type"], "SimpleItem");
    EXPECT_EQ(item["autoContinue"], true);
    EXPECT_EQ(item["doJumpId"], i + 1);
    ASSERT_EQ(item["params"].size(), 7u);
    for (const json& p : item["params"]) EXPECT_TRUE(p.is_number() || p.is_null());
    const int command = item["command"];
    const int frame = item["frame"];
    if (i == 0 && m.kind == VehicleKind::air) {
      EXPECT_EQ(command, 22);
    } else if (i + 1 == items.size()) {
      EXPECT_EQ(command, 20);
      EXPECT_EQ(frame, 2);
    } else {
      EXPECT_EQ(command, 16);
    }
    if (command != 20) {
      EXPECT_EQ(frame, 3);
      EXPECT_NEAR(item["params"][4].get<double>(), 38.72, 0.2);  // latitude
      EXPECT_NEAR(item["params"][5].get<double>(), -9.14, 0.2);  // longitude
      EXPECT_EQ(item["params"][6].get<double>(), m.kind == VehicleKind::air ? 60.0 : 0.0);
      EXPECT_EQ(item["Altitude"].get<double>(), m.kind == VehicleKind::air ? 60.0 : 0.0);
      EXPECT_EQ(item["AltitudeMode"], 1);
    }
  }
  const json& fence = plan["geoFence"];
  EXPECT_EQ(fence["version"], 2);
  EXPECT_TRUE(fence["polygons"].is_array());
  std::size_t blocking = 0;
  for (const Obstacle& o : lisbon().obstacles()) blocking += o.blocks_kind(m.kind);
  ASSERT_EQ(fence["circles"].size(), blocking);
  for (const json& c : fence["circles"]) {
    EXPECT_EQ(c["inclusion"], false);
    EXPECT_EQ(c["version"], 1);
    ASSERT_EQ(c["circle"]["center"].size(), 2u);
    EXPECT_NEAR(c["circle"]["center"][0].get<double>(), 38.72, 0.2);
    EXPECT_GT(c["circle"]["radius"].get<double>(), 0.0);
  }
  EXPECT_EQ(plan["rallyPoints"]["version"], 2);
  EXPECT_TRUE(plan["rallyPoints"]["points"].is_array());
}

TEST(QgcPlanExport, EveryFileFollowsThePublishedPlanFormat) {
  const std::vector<Mission> ms = missions();
  const std::vector<MissionFile> files = qgc_plan_files(ms);
  ASSERT_EQ(files.size(), ms.size());
  ASSERT_FALSE(files.empty());
  std::set<std::string> names;
  bool ground = false, air = false;
  for (std::size_t k = 0; k < files.size(); ++k) {
    EXPECT_TRUE(names.insert(files[k].name).second);
    EXPECT_TRUE(files[k].name.ends_with(".plan"));
    SCOPED_TRACE(files[k].name);
    expect_plan_file(json::parse(files[k].content), ms[k]);
    ground = ground || ms[k].kind == VehicleKind::ground;
    air = air || ms[k].kind == VehicleKind::air;
  }
  EXPECT_TRUE(air && ground) << "the fixture plan uses both kinds";
}

TEST(QgcPlanExport, AltitudeOptionSetsTheAirVehiclesAltitude) {
  for (const MissionFile& f : qgc_plan_files(missions(120.0))) {
    const json plan = json::parse(f.content);
    if (plan["mission"]["vehicleType"] != 2) continue;
    EXPECT_EQ(plan["mission"]["items"][0]["params"][6], 120.0);
  }
}

// The waypoints, back in local metres, keep the plan's clearance (up to the 8 decimals, about 1 mm) and
// visit every task of the sortie.
TEST(QgcPlanExport, WaypointsKeepClearanceAndVisitEveryTask) {
  for (const Mission& m : missions()) {
    const std::vector<geometry::Disc> discs = lisbon().blocking_discs(m.kind);
    std::vector<Point> path{lisbon().base()};
    for (const MissionItem& item : m.items)
      if (item.command == mav_cmd_nav_waypoint) path.push_back(geo().to_local({item.lat_deg, item.lon_deg}));
    EXPECT_GE(geometry::polyline_clearance(path, discs), -0.002) << m.vehicle;
    EXPECT_LT(distance(path.back(), lisbon().base()), 0.002) << "the last waypoint is the base";
    for (const Route& r : lisbon_plan().routes) {
      if (r.vehicle != m.vehicle) continue;
      const auto sorties = sortie_paths(r, lisbon().base());
      for (const std::string& id : sorties[m.sortie - 1].tasks) {
        const Point t = lisbon().tasks()[*lisbon().task_index(id)].position;
        double nearest = INFINITY;
        for (const Point& p : path) nearest = std::min(nearest, distance(p, t));
        EXPECT_LT(nearest, 0.002) << m.vehicle << " " << id;
      }
    }
  }
}

TEST(QgcPlanExport, ThinningDropsWaypoints) {
  std::size_t vertices = 0, waypoints = 0;
  for (const Route& r : lisbon_plan().routes) vertices += r.path.size();
  for (const Mission& m : missions())
    for (const MissionItem& item : m.items) waypoints += item.command == mav_cmd_nav_waypoint;
  EXPECT_LT(waypoints, vertices);
}

// --- QGC WPL 110 --------------------------------------------------------------------------------------------

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) out.push_back(part);
  return out;
}

TEST(WaypointsExport, EveryFileFollowsQgcWpl110) {
  const std::vector<Mission> ms = missions();
  const std::vector<MissionFile> files = waypoint_files(ms);
  ASSERT_EQ(files.size(), ms.size());
  for (std::size_t k = 0; k < files.size(); ++k) {
    SCOPED_TRACE(files[k].name);
    const std::vector<std::string> lines = split(files[k].content, '\n');
    ASSERT_GE(lines.size(), 3u);
    EXPECT_EQ(lines[0], "QGC WPL 110");
    ASSERT_EQ(lines.size(), ms[k].items.size() + 2) << "the header, the home line and one line per item";
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::vector<std::string> f = split(lines[i], '\t');
      ASSERT_EQ(f.size(), 12u) << lines[i];
      EXPECT_EQ(std::stoi(f[0]), static_cast<int>(i - 1));  // INDEX
      EXPECT_EQ(f[1], i == 1 ? "1" : "0");                    // CURRENT WP: the home line
      const int frame = std::stoi(f[2]), command = std::stoi(f[3]);
      for (int p = 4; p < 11; ++p) EXPECT_TRUE(std::isfinite(std::stod(f[p]))) << f[p];
      EXPECT_EQ(f[11], "1");  // AUTOCONTINUE
      if (i == 1) {
        EXPECT_EQ(frame, 0);
        EXPECT_EQ(command, 16);
      } else if (i + 1 == lines.size()) {
        EXPECT_EQ(command, 20);
      } else {
        EXPECT_EQ(frame, 3);
        EXPECT_TRUE(command == 16 || (command == 22 && i == 2)) << lines[i];
      }
      if (command != 20) {
        EXPECT_NEAR(std::stod(f[8]), 38.72, 0.2);  // latitude first, then longitude
        EXPECT_NEAR(std::stod(f[9]), -9.14, 0.2);
      }
    }
  }
}

}  // namespace
}  // namespace rescueplan::interchange
