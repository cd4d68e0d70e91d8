#include "formulation/scenario_io.h"

#include <fmt/format.h>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"
#include "formulation/json_fields.h"
#include "formulation/known_fields.h"
#include "formulation/scenario_objects.h"

namespace rescueplan {
namespace {

using namespace json_fields;

geometry::Box read_bounds(const json& root) {
  const json& b = required(root, "", "bounds");
  if (!b.is_array() || b.size() != 2) throw InvalidInstance("bounds", "expected [[xmin, ymin], [xmax, ymax]]");
  return {as_point(b[0], "bounds[0]"), as_point(b[1], "bounds[1]")};
}

Blocks read_blocks(const json& o, const std::string& path) {
  const json* m = member(o, "blocks");
  if (!m) return Blocks::all;
  const std::string s = as_string(*m, join(path, "blocks"));
  if (s == "all") return Blocks::all;
  if (s == "ground") return Blocks::ground;
  throw InvalidInstance(join(path, "blocks"), "unknown value " + quote_input(s) + " (expected \"all\" or \"ground\")");
}

VehicleKind read_kind(const json& v, const std::string& path) {
  const std::string s = string(v, path, "kind");
  if (s == "air") return VehicleKind::air;
  if (s == "ground") return VehicleKind::ground;
  throw InvalidInstance(join(path, "kind"), "unknown value " + quote_input(s) + " (expected \"air\" or \"ground\")");
}

}  // namespace

Obstacle json_fields::read_obstacle(const json& o, const std::string& path) {
  require_object(o, path);
  return {point(o, path, "center"), number(o, path, "radius"), read_blocks(o, path)};
}

Task json_fields::read_task(const json& o, const std::string& path) {
  require_object(o, path);
  Task t{string(o, path, "id"), point(o, path, "position"), number_or(o, path, "demand", 0.0),
         number_or(o, path, "service_time", 0.0)};
  t.priority = number_or(o, path, "priority", 1.0);
  t.deadline_s = number_or(o, path, "deadline", no_deadline);
  t.release_s = number_or(o, path, "release", 0.0);
  return t;
}

namespace {

Instance::Data read_data(const json& root, const std::string& default_name) {
  require_object(root, "");
  Instance::Data d;
  d.name = member(root, "name") ? string(root, "", "name") : default_name;
  if (const json* o = member(root, "origin")) {
    require_object(*o, "origin");
    d.origin = GeoOrigin{number(*o, "origin", "lat"), number(*o, "origin", "lon")};
  }
  d.bounds = read_bounds(root);
  d.base = point(root, "", "base");
  d.safety_distance_m = number_or(root, "", "safety_distance", 0.0);

  if (member(root, "obstacles")) {
    const json& obstacles = array(root, "", "obstacles");
    for (std::size_t k = 0; k < obstacles.size(); ++k) d.obstacles.push_back(read_obstacle(obstacles[k], index("obstacles", k)));
  }

  const json& tasks = array(root, "", "tasks");
  for (std::size_t k = 0; k < tasks.size(); ++k) d.tasks.push_back(read_task(tasks[k], index("tasks", k)));

  const json& types = array(root, "", "vehicle_types");
  for (std::size_t k = 0; k < types.size(); ++k) {
    const std::string path = index("vehicle_types", k);
    const json& v = types[k];
    require_object(v, path);
    VehicleType t;
    t.name = string(v, path, "name");
    t.kind = read_kind(v, path);
    const long long count = integer(v, path, "count");
    if (count < 0 || count > max_fleet_size)
      throw InvalidInstance(join(path, "count"), fmt::format("must be between 0 and {}, got {}", max_fleet_size, count));
    t.count = static_cast<int>(count);
    t.speed_mps = number(v, path, "speed");
    t.range_m = number(v, path, "range");
    t.payload_kg = number(v, path, "payload");
    t.energy_per_meter = number_or(v, path, "energy_per_meter", 1.0);
    t.min_turn_radius_m = number_or(v, path, "min_turn_radius", 0.0);
    if (member(v, "sorties")) {
      const long long sorties = integer(v, path, "sorties");
      if (sorties < 1 || sorties > max_sorties)
        throw InvalidInstance(join(path, "sorties"),
                              fmt::format("must be an integer between 1 and {}, got {}", max_sorties, sorties));
      t.sorties = static_cast<int>(sorties);
    }
    t.turnaround_s = number_or(v, path, "turnaround", 0.0);
    if (const json* m = member(v, "spare_supplies")) {
      if (!m->is_boolean())
        throw InvalidInstance(join(path, "spare_supplies"), "expected true or false, got " + m->dump());
      t.spare_supplies = m->get<bool>();
    }
    d.vehicle_types.push_back(std::move(t));
  }
  return d;
}

using ojson = nlohmann::ordered_json;

ojson point_json(Point p) { return ojson::array({p.x, p.y}); }

}  // namespace

nlohmann::ordered_json json_fields::vehicle_type_json(const VehicleType& v) {
  ojson type{{"name", v.name}, {"kind", to_string(v.kind)}, {"count", v.count}, {"speed", v.speed_mps},
             {"range", v.range_m}, {"payload", v.payload_kg}, {"energy_per_meter", v.energy_per_meter},
             {"min_turn_radius", v.min_turn_radius_m}};
  if (v.sorties != 1) type["sorties"] = v.sorties;
  if (v.turnaround_s != 0.0) type["turnaround"] = v.turnaround_s;
  if (v.spare_supplies) type["spare_supplies"] = true;
  return type;
}

Instance parse_scenario(const std::string& text, const std::string& source) {
  const json root = parse_text(text, source, &scenario_fields());
  try {
    const std::string stem = std::filesystem::path(source).stem().string();
    return Instance(read_data(root, stem));
  } catch (const InvalidInstance& e) {
    throw InputError(source + ": " + e.what());
  }
}

Instance read_scenario(const std::filesystem::path& path) { return parse_scenario(read_file(path), path.string()); }

std::string scenario_to_json(const Instance& instance) {
  ojson root = ojson::object();
  root["name"] = instance.name();
  if (instance.origin()) root["origin"] = ojson{{"lat", instance.origin()->lat_deg}, {"lon", instance.origin()->lon_deg}};
  root["bounds"] = ojson::array({point_json(instance.bounds().min), point_json(instance.bounds().max)});
  root["base"] = point_json(instance.base());
  root["safety_distance"] = instance.safety_distance_m();
  ojson obstacles = ojson::array();
  for (const Obstacle& o : instance.obstacles())
    obstacles.push_back(ojson{{"center", point_json(o.center)}, {"radius", o.radius_m}, {"blocks", to_string(o.blocks)}});
  root["obstacles"] = obstacles;
  ojson tasks = ojson::array();
  // The mission fields are written only where they differ from their defaults, so that a scenario of the
  // paper's model reads and writes exactly as before they existed.
  for (const Task& t : instance.tasks()) {
    ojson task{{"id", t.id}, {"position", point_json(t.position)}, {"demand", t.demand_kg},
               {"service_time", t.service_time_s}};
    if (t.priority != 1.0) task["priority"] = t.priority;
    if (t.has_deadline()) task["deadline"] = t.deadline_s;
    if (t.has_release()) task["release"] = t.release_s;
    tasks.push_back(std::move(task));
  }
  root["tasks"] = tasks;
  ojson types = ojson::array();
  for (const VehicleType& v : instance.vehicle_types()) types.push_back(json_fields::vehicle_type_json(v));
  root["vehicle_types"] = types;
  require_finite_numbers(root, "scenario");
  return root.dump(2) + "\n";
}

}  // namespace rescueplan
