#pragma once
// What every export needs from a plan and its scenario: each route's path cut into sorties, the arrival at
// each task, the vertices that must stay waypoints, and circles as polygons.

#include <optional>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "interchange/georeference.h"

namespace rescueplan::interchange {

// One base-to-base piece of a route's path, with the tasks it visits.
struct SortiePath {
  std::vector<std::string> tasks;
  geometry::Polyline path;
};

// The route's path cut at its interior returns to the base, one piece per sortie. When the path does not
// return to the base between sorties as docs/formats.md says (another tool's plan), the whole path is one
// piece holding all the route's tasks.
std::vector<SortiePath> sortie_paths(const Route& route, Point base);

// The indices of the path vertices that are the base or one of `tasks` (within a micrometre): the points a
// vehicle must reach, kept through thinning.
std::vector<std::size_t> pinned_vertices(const Instance& instance, const geometry::Polyline& path,
                                         const std::vector<std::string>& tasks);

// When each task is reached: the plan's arrivals, by task id.
std::optional<double> arrival_of(const Plan& plan, const std::string& task_id);
// The vehicle that serves the task, if any.
std::optional<std::string> vehicle_of(const Plan& plan, const std::string& task_id);

// The number of sides of the polygon that stands for a circular obstacle (RFC 7946 has no circles).
inline constexpr int circle_sides = 64;
// The circle as a closed ring of `circle_sides` + 1 vertices, counterclockwise (RFC 7946's right-hand rule
// for exterior rings), starting east of the centre.
std::vector<Point> circle_ring(Point center, double radius_m);

// Degrees rounded to 7 decimals (about 1 cm): the precision RFC 7946 recommends and the golden files hold.
double round_degrees(double degrees);

// The georeference for an export: the scenario's origin, or `fallback` (--origin). Throws InputError naming
// `scenario_path` when there is neither, or when both are given and differ (which one the user meant
// cannot be guessed, and the wrong one puts every waypoint somewhere else).
Georeference export_georeference(const Instance& instance, const std::optional<GeoOrigin>& fallback,
                                 const std::string& scenario_path);

}  // namespace rescueplan::interchange
