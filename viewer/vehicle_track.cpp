#include "viewer/vehicle_track.h"

#include <algorithm>
#include <optional>

#include "formulation/evaluate.h"

namespace rescueplan::viewer {
namespace {

// One stop of the route: a task, or the base between two sorties, and how long the vehicle stands there.
struct Stop {
  Point position;
  double dwell_s = 0.0;
};

std::vector<Stop> stops_of(const Instance& instance, const Route& route) {
  const VehicleType& type = *instance.type_of_vehicle(route.vehicle);
  const auto sorties = sorties_consistent(route) ? sorties_of(route) : std::vector<std::vector<std::string>>{route.tasks};
  std::vector<Stop> stops;
  for (std::size_t k = 0; k < sorties.size(); ++k) {
    if (k > 0) stops.push_back({instance.base(), type.turnaround_s});
    for (const std::string& id : sorties[k]) {
      const Task& task = instance.tasks()[*instance.task_index(id)];
      stops.push_back({task.position, task.service_time_s});
    }
  }
  return stops;
}

// Where a stop lies on the path: on segment path[segment] .. path[segment + 1], at `fraction` of it.
struct Place {
  std::size_t segment = 0;
  double fraction = 0.0;
};

// The same rule as the evaluator (formulation/evaluate.cpp): each stop is the first point of the path, at or
// after the previous stop, within stop_tolerance_m of it. Nothing when some stop is not on the path.
std::optional<std::vector<Place>> locate(const geometry::Polyline& path, const std::vector<Stop>& stops) {
  std::vector<Place> places;
  if (path.size() < 2) {
    for (const Stop& s : stops)
      if (path.empty() || geometry::distance(s.position, path[0]) > stop_tolerance_m) return std::nullopt;
    places.resize(stops.size());
    return places;
  }
  std::size_t segment = 0;
  double from = 0.0;
  for (const Stop& s : stops) {
    bool found = false;
    for (; segment + 1 < path.size(); ++segment) {
      const Point a = path[segment], d = path[segment + 1] - a;
      const double len2 = geometry::dot(d, d);
      double t = len2 > 0.0 ? std::clamp(geometry::dot(s.position - a, d) / len2, 0.0, 1.0) : 0.0;
      t = std::max(t, from);
      const Point q{a.x + t * d.x, a.y + t * d.y};
      if (geometry::distance(s.position, q) <= stop_tolerance_m) {
        places.push_back({segment, t});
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

Point point_on(const geometry::Polyline& path, const Place& p) {
  if (p.segment + 1 >= path.size()) return path.empty() ? Point{} : path[p.segment];
  // A stop at a vertex is that vertex, exactly: a task the path passes through is drawn where it is.
  if (p.fraction <= 0.0) return path[p.segment];
  if (p.fraction >= 1.0) return path[p.segment + 1];
  const Point a = path[p.segment], d = path[p.segment + 1] - a;
  return {a.x + p.fraction * d.x, a.y + p.fraction * d.y};
}

// Base, each stop at its arrival (standing for its dwell), base at the end: for matrix distances.
VehicleTrack track_by_stops(const Instance& instance, const Route& route) {
  const RouteMetrics m = evaluate_route(instance, route);
  VehicleTrack track{{{instance.base(), 0.0}}, TrackTiming::stops, m.stops_located};
  std::size_t task = 0, sortie = 0;
  // Stops in order: a task stop takes the next arrival, a base stop the next sortie end.
  const auto sorties = sorties_consistent(route) ? sorties_of(route) : std::vector<std::vector<std::string>>{route.tasks};
  for (std::size_t k = 0; k < sorties.size(); ++k) {
    if (k > 0 && sortie < m.sortie_end_s.size()) {
      track.samples.push_back({instance.base(), m.sortie_end_s[sortie]});
      track.samples.push_back({instance.base(), m.sortie_end_s[sortie] + instance.type_of_vehicle(route.vehicle)->turnaround_s});
      ++sortie;
    }
    for (const std::string& id : sorties[k]) {
      const Task& t = instance.tasks()[*instance.task_index(id)];
      const double a = task < m.arrivals_s.size() ? m.arrivals_s[task] : track.samples.back().time_s;
      track.samples.push_back({t.position, a});
      track.samples.push_back({t.position, a + t.service_time_s});
      ++task;
    }
  }
  if (!route.tasks.empty()) track.samples.push_back({instance.base(), std::max(m.duration_s, track.samples.back().time_s)});
  return track;
}

}  // namespace

const char* to_string(TrackTiming timing) {
  switch (timing) {
    case TrackTiming::times: return "times";
    case TrackTiming::cruise_speed: return "cruise speed";
    case TrackTiming::stops: return "stops";
  }
  return "?";
}

VehicleTrack vehicle_track(const Instance& instance, const Route& route) {
  if (instance.fixed_distances()) return track_by_stops(instance, route);
  const geometry::Polyline& path = route.path;
  VehicleTrack track;
  if (route.times && route.times->size() == path.size() && !path.empty()) {
    track.timing = TrackTiming::times;
    track.stops_located = locate(path, stops_of(instance, route)).has_value();
    for (std::size_t i = 0; i < path.size(); ++i) track.samples.push_back({path[i], (*route.times)[i]});
    return track;
  }
  if (path.empty()) {
    track.samples.push_back({instance.base(), 0.0});
    return track;
  }
  const double speed = instance.type_of_vehicle(route.vehicle)->speed_mps;
  const std::vector<Stop> stops = stops_of(instance, route);
  const auto places = locate(path, stops);
  track.stops_located = places.has_value();
  double arc = 0.0, standing_s = 0.0;  // travelled length; time spent at stops so far
  std::size_t next_stop = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) arc += geometry::distance(path[i - 1], path[i]);
    track.samples.push_back({path[i], arc / speed + standing_s});
    if (!places) continue;
    // The stops on the segment that starts here, in order: reached at their arc length, left after the dwell.
    for (; next_stop < places->size() && (*places)[next_stop].segment == i; ++next_stop) {
      const Place& p = (*places)[next_stop];
      const Point q = point_on(path, p);
      const double at = (arc + geometry::distance(path[i], q)) / speed + standing_s;
      track.samples.push_back({q, at});
      standing_s += stops[next_stop].dwell_s;
      if (stops[next_stop].dwell_s > 0.0) track.samples.push_back({q, at + stops[next_stop].dwell_s});
    }
  }
  return track;
}

}  // namespace rescueplan::viewer
