#include "formulation/evaluate.h"

#include <algorithm>
#include <stdexcept>

#include "formulation/tolerance.h"

namespace rescueplan {
namespace {

std::size_t known_task(const Instance& instance, const std::string& id) {
  const auto k = instance.task_index(id);
  if (!k) throw std::invalid_argument("unknown task \"" + id + "\"");
  return *k;
}

const VehicleType& known_type(const Instance& instance, const std::string& vehicle) {
  const VehicleType* type = instance.type_of_vehicle(vehicle);
  if (!type) throw std::invalid_argument("unknown vehicle \"" + vehicle + "\"");
  return *type;
}

// The route's stops in order: each task (its 0-based index) and, between two sorties, the base (npos).
constexpr std::size_t base_stop = static_cast<std::size_t>(-1);

std::vector<std::size_t> stops_of(const Instance& instance, const Route& route) {
  std::vector<std::size_t> stops;
  const auto sorties = sorties_consistent(route) ? sorties_of(route) : std::vector<std::vector<std::string>>{route.tasks};
  for (std::size_t k = 0; k < sorties.size(); ++k) {
    if (k > 0) stops.push_back(base_stop);
    for (const std::string& id : sorties[k]) stops.push_back(known_task(instance, id));
  }
  return stops;
}

// Where each stop lies along the path, as arc length from its start; the first point at or after the previous
// stop within stop_tolerance_m. Nothing when some stop is not on the path.
struct StopPlace {
  double arc_m = 0.0;
  std::size_t segment = 0;  // the stop lies on path[segment] .. path[segment + 1]
  double fraction = 0.0;    // where on it, 0..1
};

std::optional<std::vector<StopPlace>> locate_stops(const Instance& instance, const Route& route,
                                                   const std::vector<std::size_t>& stops) {
  const geometry::Polyline& path = route.path;
  std::vector<StopPlace> places;
  if (path.size() < 2) {
    for (std::size_t s : stops) {
      const Point p = s == base_stop ? instance.base() : instance.tasks()[s].position;
      if (path.empty() || geometry::distance(p, path[0]) > stop_tolerance_m) return std::nullopt;
      places.push_back({});
    }
    return places;
  }
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + geometry::distance(path[i - 1], path[i]);
  std::size_t segment = 0;
  double from = 0.0;
  for (std::size_t s : stops) {
    const Point p = s == base_stop ? instance.base() : instance.tasks()[s].position;
    bool found = false;
    for (; segment + 1 < path.size() && !found; ++segment) {
      const Point a = path[segment], d = path[segment + 1] - a;
      const double len2 = geometry::dot(d, d);
      double t = len2 > 0.0 ? std::clamp(geometry::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
      t = std::max(t, from);
      const Point q{a.x + t * d.x, a.y + t * d.y};
      if (geometry::distance(p, q) <= stop_tolerance_m) {
        places.push_back({arc[segment] + t * (arc[segment + 1] - arc[segment]), segment, t});
        from = t;
        found = true;
        break;
      }
      from = 0.0;
    }
    if (!found) return std::nullopt;
  }
  return places;
}

}  // namespace

bool sorties_consistent(const Route& route) {
  if (route.sorties.empty()) return true;
  std::vector<std::string> joined;
  for (const auto& sortie : route.sorties) {
    if (sortie.empty()) return false;
    joined.insert(joined.end(), sortie.begin(), sortie.end());
  }
  return joined == route.tasks;
}

double route_distance(const Instance& instance, const Route& route) {
  if (!instance.fixed_distances()) return geometry::length(route.path);
  const DistanceMatrix& m = instance.fixed_distances()->matrix;
  double total = 0.0;
  std::size_t at = 0;
  for (const std::size_t stop : stops_of(instance, route)) {
    const std::size_t next = stop == base_stop ? 0 : stop + 1;
    total += m(at, next);
    at = next;
  }
  return route.tasks.empty() ? 0.0 : total + m(at, 0);
}

RouteMetrics evaluate_route(const Instance& instance, const Route& route) {
  const VehicleType& type = known_type(instance, route.vehicle);
  RouteMetrics m;
  const std::vector<std::size_t> stops = stops_of(instance, route);
  m.distance_m = route_distance(instance, route);
  m.energy_j = type.energy_per_meter * m.distance_m;

  // The arc length (in metres of the matrix, for fixed distances) at which each stop is reached.
  std::vector<double> stop_arc;
  std::optional<std::vector<StopPlace>> places;
  if (instance.fixed_distances()) {
    const DistanceMatrix& d = instance.fixed_distances()->matrix;
    std::size_t at = 0;
    double arc = 0.0;
    for (const std::size_t stop : stops) {
      const std::size_t next = stop == base_stop ? 0 : stop + 1;
      arc += d(at, next);
      stop_arc.push_back(arc);
      at = next;
    }
  } else {
    places = locate_stops(instance, route, stops);
    m.stops_located = places.has_value();
    if (places)
      for (const StopPlace& p : *places) stop_arc.push_back(p.arc_m);
  }

  // Sortie loads always; sortie distances and arrivals where the stops are known.
  double service_s = 0.0, clock_extra_s = type.ready_s, sortie_start_arc = 0.0;
  const bool timed = route.times && !route.times->empty() && route.times->size() == route.path.size() && places;
  // The time of a place on the path, by the speed profile's times.
  const auto time_at = [&route](const StopPlace& p) {
    const auto& t = *route.times;
    return p.fraction >= 1.0 ? t[p.segment + 1] : t[p.segment] + p.fraction * (t[p.segment + 1] - t[p.segment]);
  };
  m.sortie_load_kg.push_back(0.0);
  if (m.stops_located && !route.tasks.empty()) m.sortie_start_s.push_back(timed ? route.times->front() : type.ready_s);
  for (std::size_t i = 0; i < stops.size(); ++i) {
    if (stops[i] == base_stop) {
      m.sortie_load_kg.push_back(0.0);
      if (m.stops_located) {
        m.sortie_distance_m.push_back(stop_arc[i] - sortie_start_arc);
        sortie_start_arc = stop_arc[i];
        const double back = timed ? time_at((*places)[i]) : stop_arc[i] / type.speed_mps + service_s + clock_extra_s;
        m.sortie_end_s.push_back(back);
        m.sortie_start_s.push_back(back + type.turnaround_s);
      }
      clock_extra_s += type.turnaround_s;
      continue;
    }
    const Task& task = instance.tasks()[stops[i]];
    m.sortie_load_kg.back() += task.demand_kg;
    if (m.stops_located) {
      double arrival = 0.0;
      if (timed) {
        arrival = time_at((*places)[i]);
      } else {
        arrival = stop_arc[i] / type.speed_mps + service_s + clock_extra_s;
        if (arrival < task.release_s) {  // early: it waits there until the task is released
          clock_extra_s += task.release_s - arrival;
          arrival = task.release_s;
        }
      }
      m.arrivals_s.push_back(arrival);
      m.weighted_latency_s += task.priority * arrival;
      if (!within_limit(arrival, task.deadline_s)) ++m.late_tasks;
    }
    service_s += task.service_time_s;
  }
  if (m.stops_located && !route.tasks.empty()) m.sortie_distance_m.push_back(m.distance_m - sortie_start_arc);
  if (route.tasks.empty()) m.sortie_load_kg.clear();
  for (double load : m.sortie_load_kg) m.load_kg = std::max(m.load_kg, load);
  m.duration_s = route.times && !route.times->empty() ? route.times->back()
                                                     : m.distance_m / type.speed_mps + service_s + clock_extra_s;
  if (m.stops_located && !route.tasks.empty()) m.sortie_end_s.push_back(m.duration_s);
  return m;
}

std::optional<StopArcs> stop_arcs(const Instance& instance, const Route& route) {
  if (instance.fixed_distances()) return std::nullopt;
  StopArcs out;
  out.tasks = stops_of(instance, route);
  const auto places = locate_stops(instance, route, out.tasks);
  if (!places) return std::nullopt;
  for (const StopPlace& p : *places) out.arc_m.push_back(p.arc_m);
  return out;
}

LimitCheck check_limits(const VehicleType& type, const RouteMetrics& metrics) {
  LimitCheck c;
  for (double load : metrics.sortie_load_kg) c.payload = c.payload && within_limit(load, type.payload_kg);
  for (double length : metrics.sortie_distance_m) c.range = c.range && within_limit(length, type.range_m);
  // Without located stops the sorties' lengths are unknown; the whole path is then the one measure.
  if (!metrics.stops_located && metrics.sortie_load_kg.size() <= 1)
    c.range = within_limit(metrics.distance_m, type.range_m);
  return c;
}

Evaluation evaluate(const Instance& instance, const Plan& plan) {
  Evaluation e;
  double latency = 0.0;
  int late = 0;
  for (const Route& r : plan.routes) {
    e.routes.push_back(evaluate_route(instance, r));
    const RouteMetrics& m = e.routes.back();
    e.summary.makespan_s = std::max(e.summary.makespan_s, m.duration_s);
    e.summary.total_distance_m += m.distance_m;
    e.summary.energy_j += m.energy_j;
    latency += m.weighted_latency_s;
    late += m.late_tasks;
  }
  e.summary.weighted_latency_s = latency;
  e.summary.late_tasks = late;
  return e;
}

Plan with_recomputed_metrics(const Instance& instance, Plan plan) {
  const Evaluation e = evaluate(instance, plan);
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    plan.routes[k].distance_m = e.routes[k].distance_m;
    plan.routes[k].duration_s = e.routes[k].duration_s;
    plan.routes[k].load_kg = e.routes[k].load_kg;
    if (e.routes[k].stops_located) plan.routes[k].arrivals = e.routes[k].arrivals_s;
    else plan.routes[k].arrivals.reset();
  }
  plan.summary = e.summary;
  return plan;
}

}  // namespace rescueplan
