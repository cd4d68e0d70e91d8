#include "validation/validate.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

#include "formulation/evaluate.h"
#include "formulation/tolerance.h"
#include "geometry/clearance.h"
#include "geometry/turning_radius.h"
#include "validation/clearance_check.h"
#include "validation/separation.h"

namespace rescueplan::validation {
namespace {

class Reporter {
 public:
  explicit Reporter(ValidationReport& report) : report_(report) {}
  void violation(ViolationCode code, std::string vehicle, std::string where, double amount, std::string message) {
    report_.violations.push_back({std::string(to_string(code)), std::move(vehicle), std::move(where), amount, std::move(message)});
  }
  void warning(ViolationCode code, std::string vehicle, std::string where, double amount, std::string message) {
    report_.warnings.push_back({std::string(to_string(code)), std::move(vehicle), std::move(where), amount, std::move(message)});
  }

 private:
  ValidationReport& report_;
};

bool differs(double reported, double actual, const ValidationOptions& o) {
  return !(std::abs(reported - actual) <= o.relative_tolerance * std::abs(actual) + o.absolute_tolerance);
}

// The route's tasks must be met in order along the path: each at a point of a segment at or after where the
// previous task was met. Returns, per task met at a path vertex, that vertex's index (for the turn test).
std::vector<std::size_t> check_tasks_on_path(const Instance& instance, const Route& route, const ValidationOptions& o,
                                             Reporter& out) {
  std::vector<std::size_t> vertices;
  std::size_t segment = 0;
  for (const std::string& id : route.tasks) {
    const auto k = instance.task_index(id);
    if (!k) continue;  // reported as task-unknown
    const geometry::Point p = instance.tasks()[*k].position;
    bool met = false;
    for (std::size_t s = segment; s + 1 < route.path.size() && !met; ++s)
      if (geometry::distance_to_segment(p, route.path[s], route.path[s + 1]) <= o.position_tolerance_m) {
        segment = s;
        met = true;
        if (geometry::distance(p, route.path[s]) <= o.position_tolerance_m) vertices.push_back(s);
        else if (geometry::distance(p, route.path[s + 1]) <= o.position_tolerance_m) vertices.push_back(s + 1);
      }
    if (!met && route.path.size() == 1 && geometry::distance(p, route.path[0]) <= o.position_tolerance_m) met = true;
    if (!met)
      out.violation(ViolationCode::task_not_on_path, route.vehicle, id, 0.0,
                    fmt::format("the path does not pass through {} at ({:g}, {:g}) after the previous task", id, p.x, p.y));
  }
  return vertices;
}

// A vehicle that turns by theta at a vertex with radius R cuts the corner and passes R (1 / cos(theta/2) - 1)
// from it; at a task that gap must stay within the tolerance, or the vehicle misses the task.
void check_turns_at_tasks(const Route& route, const std::vector<std::size_t>& vertices, double radius,
                          const ValidationOptions& o, Reporter& out) {
  for (std::size_t v : vertices) {
    if (v == 0 || v + 1 >= route.path.size()) continue;
    const geometry::Point u = route.path[v] - route.path[v - 1], w = route.path[v + 1] - route.path[v];
    const double theta = std::atan2(std::abs(geometry::cross(u, w)), geometry::dot(u, w));
    // A reversal admits no radius at all (the vehicle would pass infinitely far): its amount is the whole
    // radius, so that it stays a number a plan file can hold.
    if (theta >= std::numbers::pi - 1e-12) {
      out.violation(ViolationCode::curvature, route.vehicle, fmt::format("path[{}]", v), radius,
                    fmt::format("the path reverses at a task point: no turning radius admits that (minimum {:g} m)", radius));
      continue;
    }
    const double miss = radius * (1.0 / std::cos(theta / 2.0) - 1.0);
    if (miss > o.task_pass_tolerance_m)
      out.violation(ViolationCode::curvature, route.vehicle, fmt::format("path[{}]", v), miss,
                    fmt::format("the path turns by {:.1f} deg at a task point: with turning radius {:g} m the vehicle "
                                "passes {:.2f} m from it (tolerance {:g} m)",
                                theta * 180.0 / std::numbers::pi, radius, miss, o.task_pass_tolerance_m));
  }
}

void check_route_geometry(const Instance& instance, const Route& route, const VehicleType& type,
                          const ValidationOptions& o, Reporter& out) {
  if (route.path.empty()) {
    if (!route.tasks.empty()) out.violation(ViolationCode::path_not_at_base, route.vehicle, "path", 0.0, "the path is empty");
    return;
  }
  const geometry::Point base = instance.base();
  const double start_gap = geometry::distance(route.path.front(), base);
  const double end_gap = geometry::distance(route.path.back(), base);
  if (start_gap > o.position_tolerance_m)
    out.violation(ViolationCode::path_not_at_base, route.vehicle, "start", start_gap, fmt::format("the path starts {:.3f} m from the base", start_gap));
  if (end_gap > o.position_tolerance_m)
    out.violation(ViolationCode::path_not_at_base, route.vehicle, "end", end_gap, fmt::format("the path ends {:.3f} m from the base", end_gap));
  const std::vector<std::size_t> task_vertices = check_tasks_on_path(instance, route, o, out);

  const geometry::Box& box = instance.bounds();
  for (std::size_t i = 0; i < route.path.size(); ++i) {
    const geometry::Point p = route.path[i];
    const double outside = std::max({box.min.x - p.x, p.x - box.max.x, box.min.y - p.y, p.y - box.max.y, 0.0});
    if (outside > o.position_tolerance_m)
      out.violation(ViolationCode::out_of_bounds, route.vehicle, fmt::format("path[{}]", i), outside,
                    fmt::format("path point ({:g}, {:g}) is {:.3f} m outside the map", p.x, p.y, outside));
  }

  for (const ClearanceBreach& b : clearance_breaches(instance, type.kind, route.path, o.clearance_tolerance_m))
    out.violation(ViolationCode::clearance, route.vehicle, fmt::format("segment {}", b.segment), b.shortfall_m,
                  fmt::format("segment {} comes {:.3f} m from obstacle {}, {:.3f} m inside its safety distance",
                              b.segment, b.distance_to_obstacle_m, b.obstacle, b.shortfall_m));

  if (type.kind == VehicleKind::ground && type.min_turn_radius_m > 0.0) {
    check_turns_at_tasks(route, task_vertices, type.min_turn_radius_m, o, out);
    const std::vector<double> radii = geometry::admissible_radii(route.path);
    for (std::size_t s = 0; s < radii.size(); ++s)
      if (radii[s] < type.min_turn_radius_m * (1.0 - 1e-9) - o.position_tolerance_m)
        out.violation(ViolationCode::curvature, route.vehicle, fmt::format("segment {}", s), type.min_turn_radius_m - radii[s],
                      fmt::format("segment {} admits a turning radius of {:.3f} m, below the minimum {:g} m", s,
                                  radii[s], type.min_turn_radius_m));
  }
}

void check_times(const Route& route, const VehicleType& type, const ValidationOptions& o, Reporter& out) {
  if (!route.times) return;
  const auto& times = *route.times;
  if (times.size() != route.path.size()) {
    out.violation(ViolationCode::times_invalid, route.vehicle, "times", 0.0,
                  fmt::format("{} times for {} path points", times.size(), route.path.size()));
    return;
  }
  if (!times.empty() && times.front() < 0.0)
    out.violation(ViolationCode::times_invalid, route.vehicle, "times[0]", -times.front(), "the first time is negative");
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double dt = times[i] - times[i - 1];
    const double length = geometry::distance(route.path[i - 1], route.path[i]);
    if (dt < 0.0 || (dt == 0.0 && length > o.position_tolerance_m)) {
      out.violation(ViolationCode::times_invalid, route.vehicle, fmt::format("times[{}]", i), -dt,
                    fmt::format("times[{}] = {:g} s does not increase after {:g} s", i, times[i], times[i - 1]));
      continue;
    }
    if (dt > 0.0 && length / dt > type.speed_mps * (1.0 + o.relative_tolerance) + 1e-9)
      out.violation(ViolationCode::times_invalid, route.vehicle, fmt::format("segment {}", i - 1), length / dt - type.speed_mps,
                    fmt::format("segment {} implies {:.3f} m/s, above the speed {:g} m/s", i - 1, length / dt, type.speed_mps));
  }
}

// The sorties: consistent with the tasks, no more than the type allows, each closed at the base.
void check_sorties(const Instance& instance, const Route& route, const VehicleType& type, const RouteMetrics& m,
                   Reporter& out) {
  if (!sorties_consistent(route)) {
    out.violation(ViolationCode::sorties_invalid, route.vehicle, "sorties", 0.0,
                  "the sorties do not cut the route's tasks, in order, into non-empty parts");
    return;
  }
  const std::size_t sorties = sorties_of(route).size();
  if (sorties > static_cast<std::size_t>(type.sorties))
    out.violation(ViolationCode::sorties_exceeded, route.vehicle, "sorties", static_cast<double>(sorties - type.sorties),
                  fmt::format("{} sorties, more than the {} a {} vehicle may fly", sorties, type.sorties, type.name));
  // Every task on the path but some base return missing: the path does not close a sortie.
  if (!m.stops_located && sorties > 1) {
    Route tasks_only = route;
    tasks_only.sorties.clear();
    if (evaluate_route(instance, tasks_only).stops_located)
      out.violation(ViolationCode::sortie_not_closed, route.vehicle, "path", 0.0,
                    "the path does not return to the base between two sorties");
  }
}

// Arrivals against releases and deadlines, and the reported arrivals against the recomputed ones. (Without
// `times` the timing rule waits for a release; with them the speed profile must.)
void check_arrivals(const Instance& instance, const Route& route, const RouteMetrics& m, const ValidationOptions& o,
                    Reporter& out) {
  if (!m.stops_located) return;
  for (std::size_t i = 0; i < route.tasks.size() && i < m.arrivals_s.size(); ++i) {
    const Task& task = instance.tasks()[*instance.task_index(route.tasks[i])];
    if (m.arrivals_s[i] + o.absolute_tolerance < task.release_s)
      out.violation(ViolationCode::task_before_release, route.vehicle, task.id, task.release_s - m.arrivals_s[i],
                    fmt::format("{} is reached at {:.1f} s, before its release at {:g} s", task.id, m.arrivals_s[i],
                                task.release_s));
    if (!within_limit(m.arrivals_s[i], task.deadline_s))
      out.violation(ViolationCode::deadline_missed, route.vehicle, task.id, m.arrivals_s[i] - task.deadline_s,
                    fmt::format("{} is reached at {:.1f} s, {:.1f} s after its deadline of {:g} s", task.id, m.arrivals_s[i],
                                m.arrivals_s[i] - task.deadline_s, task.deadline_s));
  }
  if (!route.arrivals) return;
  if (route.arrivals->size() != route.tasks.size()) {
    out.violation(ViolationCode::arrivals_mismatch, route.vehicle, "arrivals", 0.0,
                  fmt::format("{} arrivals for {} tasks", route.arrivals->size(), route.tasks.size()));
    return;
  }
  for (std::size_t i = 0; i < route.tasks.size(); ++i)
    if (differs((*route.arrivals)[i], m.arrivals_s[i], o)) {
      out.violation(ViolationCode::arrivals_mismatch, route.vehicle, route.tasks[i], (*route.arrivals)[i] - m.arrivals_s[i],
                    fmt::format("{} reports arrival {:g} s at {}, recomputed {:g} s", route.vehicle, (*route.arrivals)[i],
                                route.tasks[i], m.arrivals_s[i]));
      return;  // the first is enough: every later arrival usually shifts with it
    }
}

// The checks of one route that need no other route: its path and times, and, when every task is known, its
// payload, range and reported numbers. Returns the recomputed metrics then, else nothing.
std::optional<RouteMetrics> check_route(const Instance& instance, const Route& route, const VehicleType& type,
                                        const ValidationOptions& o, Reporter& out) {
  check_route_geometry(instance, route, type, o, out);
  check_times(route, type, o, out);
  for (const std::string& id : route.tasks)
    if (!instance.task_index(id)) return std::nullopt;

  const RouteMetrics m = evaluate_route(instance, route);
  check_sorties(instance, route, type, m, out);
  const LimitCheck limits = check_limits(type, m);
  const bool several = m.sortie_load_kg.size() > 1;
  if (!limits.payload)
    for (std::size_t k = 0; k < m.sortie_load_kg.size(); ++k)
      if (!within_limit(m.sortie_load_kg[k], type.payload_kg))
        out.violation(ViolationCode::payload_exceeded, route.vehicle, several ? fmt::format("sortie {}", k + 1) : "",
                      m.sortie_load_kg[k] - type.payload_kg,
                      several ? fmt::format("sortie {} load {:g} kg exceeds payload {:g} kg", k + 1, m.sortie_load_kg[k], type.payload_kg)
                              : fmt::format("load {:g} kg exceeds payload {:g} kg", m.sortie_load_kg[k], type.payload_kg));
  if (!limits.range) {
    if (m.sortie_distance_m.empty())
      out.violation(ViolationCode::range_exceeded, route.vehicle, "path", m.distance_m - type.range_m,
                    fmt::format("path {:.1f} m exceeds range {:g} m", m.distance_m, type.range_m));
    for (std::size_t k = 0; k < m.sortie_distance_m.size(); ++k)
      if (!within_limit(m.sortie_distance_m[k], type.range_m))
        out.violation(ViolationCode::range_exceeded, route.vehicle, several ? fmt::format("sortie {}", k + 1) : "path",
                      m.sortie_distance_m[k] - type.range_m,
                      several ? fmt::format("sortie {} flies {:.1f} m, beyond the range {:g} m", k + 1, m.sortie_distance_m[k], type.range_m)
                              : fmt::format("path {:.1f} m exceeds range {:g} m", m.sortie_distance_m[k], type.range_m));
  }
  check_arrivals(instance, route, m, o, out);
  const std::pair<const char*, std::pair<double, double>> claims[] = {
      {"distance_m", {route.distance_m, m.distance_m}},
      {"duration_s", {route.duration_s, m.duration_s}},
      {"load_kg", {route.load_kg, m.load_kg}}};
  for (const auto& [field, values] : claims)
    if (differs(values.first, values.second, o))
      out.violation(ViolationCode::summary_mismatch, route.vehicle, field, values.first - values.second,
                    fmt::format("{} reports {} = {:g}, recomputed {:g}", route.vehicle, field, values.first, values.second));
  return m;
}

}  // namespace

ValidationReport validate_route(const Instance& instance, const Route& route, const ValidationOptions& o) {
  ValidationReport report;
  Reporter out(report);
  const VehicleType* type = instance.type_of_vehicle(route.vehicle);
  if (!type) {
    out.violation(ViolationCode::vehicle_unknown, route.vehicle, "", 0.0, fmt::format("no vehicle \"{}\" in the scenario", route.vehicle));
    return report;
  }
  for (const std::string& id : route.tasks)
    if (!instance.task_index(id))
      out.violation(ViolationCode::task_unknown, route.vehicle, id, 0.0, fmt::format("no task \"{}\" in the scenario", id));
  check_route(instance, route, *type, o, out);
  return report;
}

ValidationReport validate_plan(const Instance& instance, const Plan& plan, const ValidationOptions& o) {
  ValidationReport report;
  Reporter out(report);
  std::map<std::string, int> served;
  std::map<std::string, int> routes_of_vehicle;
  PlanSummary actual;
  bool summary_computable = true;
  double latency = 0.0;
  int late = 0;
  bool timing_known = true;

  for (const Route& route : plan.routes) {
    const auto v = instance.vehicle_index(route.vehicle);
    if (!v) {
      out.violation(ViolationCode::vehicle_unknown, route.vehicle, "", 0.0, fmt::format("no vehicle \"{}\" in the scenario", route.vehicle));
      summary_computable = false;
      continue;
    }
    if (++routes_of_vehicle[route.vehicle] == 2)
      out.violation(ViolationCode::vehicle_reused, route.vehicle, "", 0.0, fmt::format("{} has more than one route", route.vehicle));
    const VehicleType& type = instance.vehicle_types()[instance.vehicles()[*v].type];

    for (const std::string& id : route.tasks) {
      if (!instance.task_index(id)) {
        out.violation(ViolationCode::task_unknown, route.vehicle, id, 0.0, fmt::format("no task \"{}\" in the scenario", id));
        continue;
      }
      if (++served[id] == 2)
        out.violation(ViolationCode::task_duplicated, route.vehicle, id, 0.0, fmt::format("{} is served more than once", id));
    }
    const std::optional<RouteMetrics> m = check_route(instance, route, type, o, out);
    if (!m) {
      summary_computable = false;
      continue;
    }
    actual.makespan_s = std::max(actual.makespan_s, m->duration_s);
    actual.total_distance_m += m->distance_m;
    actual.energy_j += m->energy_j;
    latency += m->weighted_latency_s;
    late += m->late_tasks;
    timing_known = timing_known && m->stops_located;
  }

  for (const Task& t : instance.tasks())
    if (served.find(t.id) == served.end())
      out.violation(ViolationCode::task_missing, "", t.id, 0.0, fmt::format("{} is not served by any route", t.id));

  if (summary_computable) {
    const std::pair<const char*, std::pair<double, double>> claims[] = {
        {"makespan_s", {plan.summary.makespan_s, actual.makespan_s}},
        {"total_distance_m", {plan.summary.total_distance_m, actual.total_distance_m}},
        {"energy_j", {plan.summary.energy_j, actual.energy_j}}};
    for (const auto& [field, values] : claims)
      if (differs(values.first, values.second, o))
        out.violation(ViolationCode::summary_mismatch, "", std::string("summary.") + field, values.first - values.second,
                      fmt::format("summary reports {} = {:g}, recomputed {:g}", field, values.first, values.second));
    // Plans written before the mission fields existed do not report them; nothing to compare then.
    if (timing_known && plan.summary.weighted_latency_s && differs(*plan.summary.weighted_latency_s, latency, o))
      out.violation(ViolationCode::summary_mismatch, "", "summary.weighted_latency_s", *plan.summary.weighted_latency_s - latency,
                    fmt::format("summary reports weighted_latency_s = {:g}, recomputed {:g}", *plan.summary.weighted_latency_s, latency));
    if (timing_known && plan.summary.late_tasks && *plan.summary.late_tasks != late)
      out.violation(ViolationCode::summary_mismatch, "", "summary.late_tasks", *plan.summary.late_tasks - late,
                    fmt::format("summary reports late_tasks = {}, recomputed {}", *plan.summary.late_tasks, late));
  }

  // Separation: warnings only.
  const double zone = o.base_zone_m >= 0.0 ? o.base_zone_m : 10.0 * instance.safety_distance_m();
  if (instance.safety_distance_m() > 0.0) {
    std::vector<std::pair<const Route*, TimedPath>> timed;
    for (const Route& r : plan.routes)
      if (instance.vehicle_index(r.vehicle)) timed.emplace_back(&r, timed_path(instance, r));
    std::vector<const TimedPath*> paths;
    for (const auto& [route, path] : timed) paths.push_back(&path);
    const auto kind = [&](const Route* r) {
      return instance.vehicle_types()[instance.vehicles()[*instance.vehicle_index(r->vehicle)].type].kind;
    };
    // In the order of the pairs (i, j), i < j, as comparing every pair would report them.
    for (const auto& [i, j] : pairs_to_compare(paths, instance.base(), zone, instance.safety_distance_m())) {
      if (kind(timed[i].first) != kind(timed[j].first)) continue;
      for (const Approach& a : close_approaches(timed[i].second, timed[j].second, instance.base(), zone,
                                                instance.safety_distance_m()))
        out.warning(ViolationCode::separation, timed[i].first->vehicle + "," + timed[j].first->vehicle, fmt::format("t={:.1f}s", a.time_s),
                    instance.safety_distance_m() - a.distance_m,
                    fmt::format("{} and {} come {:.1f} m apart at t = {:.1f} s", timed[i].first->vehicle,
                                timed[j].first->vehicle, a.distance_m, a.time_s));
    }
  }
  return report;
}

std::string format_violation(const Violation& v) {
  std::string who = v.vehicle.empty() ? "" : " " + v.vehicle;
  std::string where = v.where.empty() ? "" : " " + v.where;
  return fmt::format("{}{}{}: {}", v.code, who, where, v.message);
}

}  // namespace rescueplan::validation
