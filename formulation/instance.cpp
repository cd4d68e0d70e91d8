#include "formulation/instance.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>

#include "formulation/input_error.h"
#include "geometry/obstacles.h"

namespace rescueplan {
namespace {

std::string at(const char* list, std::size_t i, const char* field) {
  return fmt::format("{}[{}].{}", list, i, field);
}

void require_finite(double value, const std::string& field) {
  if (!std::isfinite(value)) throw InvalidInstance(field, "must be a finite number");
}

void require_positive(double value, const std::string& field) {
  if (std::isnan(value) || value <= 0.0) throw InvalidInstance(field, fmt::format("must be > 0, got {:g}", value));
}

void require_non_negative(double value, const std::string& field) {
  require_finite(value, field);
  if (value < 0.0) throw InvalidInstance(field, fmt::format("must be >= 0, got {:g}", value));
}

void require_at_most(double value, double limit, const char* unit, const std::string& field) {
  if (value > limit) throw InvalidInstance(field, fmt::format("{:g} {} is beyond the limit of {:g} {}", value, unit, limit, unit));
}

// Coordinates within +-max_length_m: distances between any two points stay finite and exact enough.
void require_finite(Point p, const std::string& field) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InvalidInstance(field, "coordinates must be finite");
  if (std::abs(p.x) > max_length_m || std::abs(p.y) > max_length_m)
    throw InvalidInstance(field, fmt::format("({:g}, {:g}): coordinates must be within +-{:g} m", p.x, p.y, max_length_m));
}

// A location must lie in the map and outside every inflated obstacle (on its boundary is allowed: a path
// may touch the inflated circle, which is exactly the safety distance).
void require_free(const Instance::Data& d, Point p, const std::string& field) {
  if (!d.bounds.contains(p))
    throw InvalidInstance(field, fmt::format("({:g}, {:g}) is outside bounds [[{:g}, {:g}], [{:g}, {:g}]]", p.x, p.y,
                                             d.bounds.min.x, d.bounds.min.y, d.bounds.max.x, d.bounds.max.y));
  for (std::size_t k = 0; k < d.obstacles.size(); ++k) {
    const Obstacle& o = d.obstacles[k];
    const double inflated = o.radius_m + d.safety_distance_m;
    if (geometry::distance(p, o.center) < inflated)
      throw InvalidInstance(field, fmt::format("inside obstacle {} (inflated radius {:g} m)", k, inflated));
  }
}

}  // namespace

Instance::Instance(Data data) : data_(std::move(data)) {
  const Data& d = data_;
  require_finite(d.bounds.min, "bounds");
  require_finite(d.bounds.max, "bounds");
  if (!(d.bounds.min.x < d.bounds.max.x && d.bounds.min.y < d.bounds.max.y))
    throw InvalidInstance("bounds", "must be [[xmin, ymin], [xmax, ymax]] with xmin < xmax and ymin < ymax");
  require_non_negative(d.safety_distance_m, "safety_distance");
  require_at_most(d.safety_distance_m, max_length_m, "m", "safety_distance");

  if (d.obstacles.size() > max_obstacles)
    throw InvalidInstance("obstacles", fmt::format("{} obstacles, more than the limit of {}", d.obstacles.size(), max_obstacles));
  for (std::size_t k = 0; k < d.obstacles.size(); ++k) {
    require_finite(d.obstacles[k].center, at("obstacles", k, "center"));
    require_finite(d.obstacles[k].radius_m, at("obstacles", k, "radius"));
    require_positive(d.obstacles[k].radius_m, at("obstacles", k, "radius"));
    require_at_most(d.obstacles[k].radius_m, max_length_m, "m", at("obstacles", k, "radius"));
  }
  require_finite(d.base, "base");
  require_free(d, d.base, "base");
  if (d.origin) {
    if (!std::isfinite(d.origin->lat_deg) || d.origin->lat_deg < -90.0 || d.origin->lat_deg > 90.0)
      throw InvalidInstance("origin.lat", fmt::format("must be a latitude in [-90, 90] degrees, got {:g}", d.origin->lat_deg));
    if (!std::isfinite(d.origin->lon_deg) || d.origin->lon_deg < -180.0 || d.origin->lon_deg > 180.0)
      throw InvalidInstance("origin.lon",
                            fmt::format("must be a longitude in [-180, 180] degrees, got {:g}", d.origin->lon_deg));
  }

  if (d.vehicle_types.empty()) throw InvalidInstance("vehicle_types", "no vehicle types: the fleet is empty");
  std::set<std::string> type_names;
  long long fleet = 0;
  for (std::size_t k = 0; k < d.vehicle_types.size(); ++k) {
    const VehicleType& t = d.vehicle_types[k];
    if (t.name.empty()) throw InvalidInstance(at("vehicle_types", k, "name"), "must not be empty");
    if (!type_names.insert(t.name).second)
      throw InvalidInstance(at("vehicle_types", k, "name"), "duplicate type name " + quote_input(t.name));
    if (t.count < 0 || t.count > max_fleet_size)
      throw InvalidInstance(at("vehicle_types", k, "count"),
                            fmt::format("must be between 0 and {}, got {}", max_fleet_size, t.count));
    require_finite(t.speed_mps, at("vehicle_types", k, "speed"));
    require_positive(t.speed_mps, at("vehicle_types", k, "speed"));
    if (t.speed_mps < min_speed_mps)
      throw InvalidInstance(at("vehicle_types", k, "speed"),
                            fmt::format("{:g} m/s is below the least speed of {:g} m/s", t.speed_mps, min_speed_mps));
    require_positive(t.range_m, at("vehicle_types", k, "range"));  // +infinity allowed: unlimited
    if (!(t.payload_kg >= 0.0))  // +infinity allowed: unlimited (TSP files)
      throw InvalidInstance(at("vehicle_types", k, "payload"), fmt::format("must be >= 0, got {:g}", t.payload_kg));
    if (std::isfinite(t.payload_kg)) require_at_most(t.payload_kg, max_mass_kg, "kg", at("vehicle_types", k, "payload"));
    require_non_negative(t.energy_per_meter, at("vehicle_types", k, "energy_per_meter"));
    require_at_most(t.energy_per_meter, max_energy_per_meter, "J/m", at("vehicle_types", k, "energy_per_meter"));
    require_non_negative(t.min_turn_radius_m, at("vehicle_types", k, "min_turn_radius"));
    require_at_most(t.min_turn_radius_m, max_length_m, "m", at("vehicle_types", k, "min_turn_radius"));
    if (t.sorties < 1 || t.sorties > max_sorties)
      throw InvalidInstance(at("vehicle_types", k, "sorties"),
                            fmt::format("must be an integer between 1 and {}, got {}", max_sorties, t.sorties));
    require_non_negative(t.turnaround_s, at("vehicle_types", k, "turnaround"));
    require_at_most(t.turnaround_s, max_time_s, "s", at("vehicle_types", k, "turnaround"));
    require_non_negative(t.ready_s, at("vehicle_types", k, "ready"));
    require_at_most(t.ready_s, max_time_s, "s", at("vehicle_types", k, "ready"));
    fleet += t.count;
  }
  if (fleet == 0) throw InvalidInstance("vehicle_types", "no vehicles at all: every count is 0");
  if (fleet > max_fleet_size)
    throw InvalidInstance("vehicle_types",
                          fmt::format("{} vehicles in all, more than the limit of {}", fleet, max_fleet_size));
  if (d.tasks.size() > max_tasks)
    throw InvalidInstance("tasks", fmt::format("{} tasks, more than the limit of {}", d.tasks.size(), max_tasks));

  std::set<std::string> ids;
  for (std::size_t k = 0; k < d.tasks.size(); ++k) {
    const Task& t = d.tasks[k];
    if (t.id.empty()) throw InvalidInstance(at("tasks", k, "id"), "must not be empty");
    if (!ids.insert(t.id).second) throw InvalidInstance(at("tasks", k, "id"), "duplicate task id " + quote_input(t.id));
    require_finite(t.position, at("tasks", k, "position"));
    require_free(d, t.position, at("tasks", k, "position"));
    require_non_negative(t.demand_kg, at("tasks", k, "demand"));
    require_at_most(t.demand_kg, max_mass_kg, "kg", at("tasks", k, "demand"));
    require_non_negative(t.service_time_s, at("tasks", k, "service_time"));
    require_at_most(t.service_time_s, max_time_s, "s", at("tasks", k, "service_time"));
    require_non_negative(t.priority, at("tasks", k, "priority"));
    require_at_most(t.priority, max_priority, "", at("tasks", k, "priority"));
    if (t.has_deadline()) {
      require_finite(t.deadline_s, at("tasks", k, "deadline"));
      require_positive(t.deadline_s, at("tasks", k, "deadline"));
      require_at_most(t.deadline_s, max_time_s, "s", at("tasks", k, "deadline"));
    }
    require_finite(t.release_s, at("tasks", k, "release"));
    require_non_negative(t.release_s, at("tasks", k, "release"));
    require_at_most(t.release_s, max_time_s, "s", at("tasks", k, "release"));
    if (t.has_deadline() && t.release_s > t.deadline_s)
      throw InvalidInstance(at("tasks", k, "release"),
                            fmt::format("{:g} s is after the task's deadline, {:g} s", t.release_s, t.deadline_s));
    bool carried = false;
    for (const VehicleType& v : d.vehicle_types) carried = carried || (v.count > 0 && t.demand_kg <= v.payload_kg);
    if (!carried)
      throw InvalidInstance(at("tasks", k, "demand"),
                            fmt::format("{:g} kg exceeds the payload of every vehicle type", t.demand_kg));
  }

  if (d.fixed_distances) {
    if (!d.obstacles.empty()) throw InvalidInstance("obstacles", "an instance with fixed distances has no obstacles");
    const std::size_t n = d.tasks.size() + 1;
    if (d.fixed_distances->matrix.size() != n)
      throw InvalidInstance("distances", fmt::format("matrix is {0}x{0}, expected {1}x{1}",
                                                     d.fixed_distances->matrix.size(), n));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const double v = d.fixed_distances->matrix(i, j);
        if (std::isnan(v)) throw InvalidInstance("distances", fmt::format("entry ({}, {}) is not a number", i, j));
        if (v < 0.0) throw InvalidInstance("distances", fmt::format("entry ({}, {}) is {:g}: must be >= 0", i, j, v));
        if (!std::isfinite(v)) throw InvalidInstance("distances", fmt::format("entry ({}, {}) is infinite", i, j));
      }
  }

  for (std::size_t k = 0; k < d.vehicle_types.size(); ++k)
    for (int i = 1; i <= d.vehicle_types[k].count; ++i)
      vehicles_.push_back({fmt::format("{}-{}", d.vehicle_types[k].name, i), k});
  has_deadlines_ = std::any_of(d.tasks.begin(), d.tasks.end(), [](const Task& t) { return t.has_deadline(); });
  has_multiple_sorties_ =
      std::any_of(d.vehicle_types.begin(), d.vehicle_types.end(), [](const VehicleType& v) { return v.sorties > 1; });
  has_ready_times_ =
      std::any_of(d.vehicle_types.begin(), d.vehicle_types.end(), [](const VehicleType& v) { return v.ready_s > 0.0; });
  has_release_times_ = std::any_of(d.tasks.begin(), d.tasks.end(), [](const Task& t) { return t.has_release(); });
}

std::optional<std::size_t> Instance::task_index(const std::string& id) const {
  for (std::size_t k = 0; k < data_.tasks.size(); ++k)
    if (data_.tasks[k].id == id) return k;
  return std::nullopt;
}

std::optional<std::size_t> Instance::vehicle_index(const std::string& name) const {
  for (std::size_t k = 0; k < vehicles_.size(); ++k)
    if (vehicles_[k].name == name) return k;
  return std::nullopt;
}

const VehicleType* Instance::type_of_vehicle(const std::string& name) const {
  const auto v = vehicle_index(name);
  return v ? &data_.vehicle_types[vehicles_[*v].type] : nullptr;
}

std::optional<std::size_t> Instance::type_index(const std::string& name) const {
  for (std::size_t k = 0; k < data_.vehicle_types.size(); ++k)
    if (data_.vehicle_types[k].name == name) return k;
  return std::nullopt;
}

std::vector<geometry::Disc> Instance::blocking_discs(VehicleKind kind) const {
  std::vector<geometry::Obstacle> raw;
  for (const Obstacle& o : data_.obstacles) raw.push_back({{o.center, o.radius_m}, o.blocks == Blocks::all});
  return geometry::blocking_discs(raw, data_.safety_distance_m, kind);
}

const char* to_string(Blocks blocks) { return blocks == Blocks::all ? "all" : "ground"; }
const char* to_string(VehicleKind kind) { return kind == VehicleKind::air ? "air" : "ground"; }

}  // namespace rescueplan
