#include "interchange/plan_geometry.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "formulation/input_error.h"

namespace rescueplan::interchange {

namespace {
constexpr double same_point_m = 1e-6;
}

std::vector<SortiePath> sortie_paths(const Route& route, Point base) {
  const std::vector<std::vector<std::string>> sorties = sorties_of(route);
  std::vector<SortiePath> pieces;
  SortiePath current;
  for (std::size_t i = 0; i < route.path.size(); ++i) {
    current.path.push_back(route.path[i]);
    const bool interior = i > 0 && i + 1 < route.path.size();
    if (interior && geometry::distance(route.path[i], base) <= same_point_m) {
      pieces.push_back(std::move(current));
      current = SortiePath{};
      current.path.push_back(route.path[i]);
    }
  }
  pieces.push_back(std::move(current));
  if (pieces.size() != sorties.size()) return {SortiePath{route.tasks, route.path}};
  for (std::size_t k = 0; k < pieces.size(); ++k) pieces[k].tasks = sorties[k];
  return pieces;
}

std::vector<std::size_t> pinned_vertices(const Instance& instance, const geometry::Polyline& path,
                                         const std::vector<std::string>& tasks) {
  std::vector<Point> targets{instance.base()};
  for (const std::string& id : tasks)
    if (const auto k = instance.task_index(id)) targets.push_back(instance.tasks()[*k].position);
  std::vector<std::size_t> pinned;
  for (std::size_t i = 0; i < path.size(); ++i)
    for (const Point& t : targets)
      if (geometry::distance(path[i], t) <= same_point_m) {
        pinned.push_back(i);
        break;
      }
  return pinned;
}

std::optional<double> arrival_of(const Plan& plan, const std::string& task_id) {
  for (const Route& r : plan.routes) {
    if (!r.arrivals || r.arrivals->size() != r.tasks.size()) continue;
    for (std::size_t k = 0; k < r.tasks.size(); ++k)
      if (r.tasks[k] == task_id) return (*r.arrivals)[k];
  }
  return std::nullopt;
}

std::optional<std::string> vehicle_of(const Plan& plan, const std::string& task_id) {
  for (const Route& r : plan.routes)
    for (const std::string& t : r.tasks)
      if (t == task_id) return r.vehicle;
  return std::nullopt;
}

std::vector<Point> circle_ring(Point center, double radius_m) {
  std::vector<Point> ring;
  for (int k = 0; k < circle_sides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / circle_sides;
    ring.push_back({center.x + radius_m * std::cos(a), center.y + radius_m * std::sin(a)});
  }
  ring.push_back(ring.front());
  return ring;
}

double round_degrees(double degrees) {
  const double r = std::round(degrees * 1e7) / 1e7;
  return r == 0.0 ? 0.0 : r;  // no "-0.0" in the files
}

Georeference export_georeference(const Instance& instance, const std::optional<GeoOrigin>& fallback,
                                 const std::string& scenario_path) {
  if (instance.origin() && fallback && !(*fallback == *instance.origin()))
    throw InputError(fmt::format(
        "{}: origin: the scenario is placed at ({:.17g}, {:.17g}); --origin {:.17g},{:.17g} would draw it "
        "elsewhere: leave --origin out, or change the scenario's origin",
        scenario_path, instance.origin()->lat_deg, instance.origin()->lon_deg, fallback->lat_deg, fallback->lon_deg));
  if (instance.origin()) return Georeference(*instance.origin());
  if (fallback) return Georeference(*fallback);
  throw InputError(scenario_path +
                   ": origin: the scenario has no origin, so its metres cannot be placed on the Earth: give "
                   "--origin lat,lon (the WGS84 position of the local point (0, 0)) or add \"origin\" to the "
                   "scenario (docs/formats.md)");
}

}  // namespace rescueplan::interchange
