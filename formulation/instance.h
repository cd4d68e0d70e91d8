#pragma once
// The mission scenario: immutable once built, validated in its constructor. Nothing downstream re-checks it.

#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/distance_matrix.h"
#include "geometry/point.h"
#include "geometry/vehicle_kind.h"

namespace rescueplan {

using geometry::Point;
using geometry::VehicleKind;

// Limits of what an instance may hold, checked on load so that no later time, length or size overflows or
// loses its meaning (docs/robustness.md).
// The most vehicles in all (so also of one type): far above any mission or benchmark fleet, low enough
// that the methods, whose work grows with the fleet, still answer (docs/robustness.md).
inline constexpr int max_fleet_size = 1000;
// The most tasks: each distance matrix has (tasks + 1)^2 entries, 800 MB at this limit.
inline constexpr std::size_t max_tasks = 10000;
// The most obstacles: every location is checked against each, and the visibility graph grows with their
// square.
inline constexpr std::size_t max_obstacles = 10000;
// The largest magnitude of a coordinate, bound, radius, length or distance, in metres: sums over any plan
// stay exact to far below a millimetre.
inline constexpr double max_length_m = 1e9;
// The slowest cruise speed: a length divided by it stays a finite time.
inline constexpr double min_speed_mps = 1e-6;
// The largest service time, in seconds (about 30 years).
inline constexpr double max_time_s = 1e9;
// The largest demand or finite payload, in kg, and energy per metre, in J/m.
inline constexpr double max_mass_kg = 1e12;
inline constexpr double max_energy_per_meter = 1e9;
// The most base-to-base trips of one vehicle: every method's work grows with them.
inline constexpr int max_sorties = 1000;
// The largest triage priority: priority times arrival time stays far below overflow.
inline constexpr double max_priority = 1e6;

// A task without a deadline may be reached at any time.
inline constexpr double no_deadline = std::numeric_limits<double>::infinity();

// Which vehicle kinds an obstacle stops. Air vehicles fly over "ground" obstacles (rubble, flooding).
enum class Blocks { all, ground };

struct Obstacle {
  Point center;
  double radius_m = 0.0;
  Blocks blocks = Blocks::all;

  bool blocks_kind(VehicleKind kind) const { return blocks == Blocks::all || kind == VehicleKind::ground; }
};

struct Task {
  std::string id;
  Point position;
  double demand_kg = 0.0;
  double service_time_s = 0.0;
  double priority = 1.0;            // triage weight in the latency objective (e.g. 9 critical, 3, 1 minor)
  double deadline_s = no_deadline;  // latest arrival; a hard constraint under every objective
  // Earliest arrival: when the casualty becomes known (a call, a find). A vehicle there sooner waits, and its
  // arrival, the start of service, is the release.
  double release_s = 0.0;

  bool has_deadline() const { return deadline_s != no_deadline; }
  bool has_release() const { return release_s > 0.0; }
};

struct VehicleType {
  std::string name;
  VehicleKind kind = VehicleKind::air;
  int count = 0;
  double speed_mps = 0.0;
  double range_m = 0.0;  // +infinity for benchmark instances with unlimited range
  double payload_kg = 0.0;
  double energy_per_meter = 1.0;
  double min_turn_radius_m = 0.0;  // 0: no limit
  int sorties = 1;                 // base-to-base trips per vehicle; range and payload hold per sortie
  double turnaround_s = 0.0;       // time at the base between two sorties (battery swap, reload)
  // Leaves the base on every sortie with its whole payload of supplies, not only its sortie's: what its
  // tasks leave over can serve a casualty found while it is out (replanning/; docs/replanning.md).
  bool spare_supplies = false;
  // When the type's vehicles are first at the base, ready to leave: 0 in a scenario; later in the remaining
  // problem of a replanned mission, where a vehicle becomes free only once it is back (replanning/).
  double ready_s = 0.0;
};

// One vehicle of the fleet, named "<type>-<k>", k = 1..count.
struct Vehicle {
  std::string name;
  std::size_t type = 0;  // index into vehicle_types()
};

// Thrown when a scenario breaks the contract of docs/formats.md. `field()` is the JSON path of the offending
// value (for example "tasks[3].position"); `what()` is "<field>: <problem>".
class InvalidInstance : public std::invalid_argument {
 public:
  InvalidInstance(std::string field, const std::string& problem)
      : std::invalid_argument(field + ": " + problem), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// Travel distances fixed by the instance itself rather than by geometry: benchmark files (CVRPLIB, TSPLIB)
// with rounded, GEO or explicit distances. When present, both vehicle kinds use this matrix and the
// instance has no obstacles. Index 0 is the base, 1..n the tasks in order.
struct FixedDistances {
  std::string convention;  // "rounded", "real", "geo", "explicit"
  DistanceMatrix matrix;
};

// Where the local frame lies on the Earth: the WGS84 latitude and longitude, in degrees, of the local
// point (0, 0); x points east and y north, in metres (docs/formats.md, "origin"). Optional: a scenario
// without it is a plain plane.
struct GeoOrigin {
  double lat_deg = 0.0;
  double lon_deg = 0.0;

  friend bool operator==(const GeoOrigin&, const GeoOrigin&) = default;
};

class Instance {
 public:
  struct Data {
    std::string name;
    geometry::Box bounds;
    Point base;
    double safety_distance_m = 0.0;
    std::vector<Obstacle> obstacles;
    std::vector<Task> tasks;
    std::vector<VehicleType> vehicle_types;
    std::optional<FixedDistances> fixed_distances;
    std::optional<GeoOrigin> origin;
  };

  // Validates everything docs/formats.md requires; throws InvalidInstance naming the field.
  explicit Instance(Data data);

  const std::string& name() const { return data_.name; }
  const geometry::Box& bounds() const { return data_.bounds; }
  Point base() const { return data_.base; }
  double safety_distance_m() const { return data_.safety_distance_m; }
  const std::vector<Obstacle>& obstacles() const { return data_.obstacles; }
  const std::vector<Task>& tasks() const { return data_.tasks; }
  const std::vector<VehicleType>& vehicle_types() const { return data_.vehicle_types; }
  const std::vector<Vehicle>& vehicles() const { return vehicles_; }
  const std::optional<FixedDistances>& fixed_distances() const { return data_.fixed_distances; }
  const std::optional<GeoOrigin>& origin() const { return data_.origin; }
  const Data& data() const { return data_; }

  // Whether any task has a deadline; whether any type may fly more than one sortie (docs/formats.md,
  // "Medical mission fields"). Methods that cannot honour these say so instead of ignoring them.
  // Decided once on construction: the heuristics ask in their inner loops.
  bool has_deadlines() const { return has_deadlines_; }
  bool has_multiple_sorties() const { return has_multiple_sorties_; }
  // Whether some type is ready only after time 0 (VehicleType::ready_s).
  bool has_ready_times() const { return has_ready_times_; }
  // Whether some task may be reached only after time 0 (Task::release_s).
  bool has_release_times() const { return has_release_times_; }
  // Whether routes must be timed by the mission model (sortie_schedule.h): deadlines, several sorties,
  // vehicles ready after time 0 or tasks released after it. The paper model's shortcuts (a route is its
  // length) do not hold then.
  bool has_mission_timing() const {
    return has_deadlines_ || has_multiple_sorties_ || has_ready_times_ || has_release_times_;
  }

  std::size_t num_tasks() const { return data_.tasks.size(); }
  // The point of location index i: 0 the base, 1..n the tasks.
  Point location(std::size_t i) const { return i == 0 ? data_.base : data_.tasks[i - 1].position; }

  std::optional<std::size_t> task_index(const std::string& id) const;      // 0-based task index
  std::optional<std::size_t> vehicle_index(const std::string& name) const;  // index into vehicles()
  // The type of the vehicle of that name, or nullptr when there is none (a plan may name any vehicle).
  const VehicleType* type_of_vehicle(const std::string& name) const;
  std::optional<std::size_t> type_index(const std::string& name) const;

  // The obstacles that block `kind`, inflated by the safety distance.
  std::vector<geometry::Disc> blocking_discs(VehicleKind kind) const;

 private:
  Data data_;
  std::vector<Vehicle> vehicles_;
  bool has_deadlines_ = false;
  bool has_multiple_sorties_ = false;
  bool has_ready_times_ = false;
  bool has_release_times_ = false;
};

const char* to_string(Blocks blocks);
const char* to_string(VehicleKind kind);

}  // namespace rescueplan
