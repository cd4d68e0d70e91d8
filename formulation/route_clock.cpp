#include "formulation/route_clock.h"

#include <algorithm>
#include <stdexcept>

#include "formulation/evaluate.h"

namespace rescueplan {

std::optional<RouteClock> RouteClock::of(const Instance& instance, const Route& route) {
  const VehicleType* type = instance.type_of_vehicle(route.vehicle);
  if (!type) throw std::invalid_argument("unknown vehicle \"" + route.vehicle + "\"");
  if (route.path.empty()) return std::nullopt;
  std::vector<double> arcs(route.path.size(), 0.0);
  for (std::size_t i = 1; i < route.path.size(); ++i) arcs[i] = arcs[i - 1] + geometry::distance(route.path[i - 1], route.path[i]);
  std::vector<Knot> knots;
  if (route.times) {
    const std::vector<double>& t = *route.times;
    if (t.size() != route.path.size()) return std::nullopt;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (i > 0 && !(t[i] >= t[i - 1])) return std::nullopt;
      knots.push_back({arcs[i], t[i]});
    }
    return RouteClock(route.path, std::move(arcs), std::move(knots));
  }
  const std::optional<StopArcs> stops = stop_arcs(instance, route);
  if (!stops) return std::nullopt;
  double dwell = type->ready_s;  // every dwell so far: the clock at arc a is a / speed + dwell
  knots.push_back({0.0, dwell});
  for (std::size_t s = 0; s < stops->tasks.size(); ++s) {
    const double a = stops->arc_m[s];
    const std::size_t task = stops->tasks[s];
    const double d = task == static_cast<std::size_t>(-1) ? type->turnaround_s : instance.tasks()[task].service_time_s;
    // Early for a task's release, it takes the leg there slower and arrives at the release, as a speed
    // profile that honours the release writes it (docs/formats.md, "Timing").
    if (task != static_cast<std::size_t>(-1) && a / type->speed_mps + dwell < instance.tasks()[task].release_s)
      dwell = instance.tasks()[task].release_s - a / type->speed_mps;
    knots.push_back({a, a / type->speed_mps + dwell});
    dwell += d;
    knots.push_back({a, a / type->speed_mps + dwell});
  }
  knots.push_back({arcs.back(), arcs.back() / type->speed_mps + dwell});
  return RouteClock(route.path, std::move(arcs), std::move(knots));
}

double RouteClock::arc_at(double t) const {
  if (t <= knots_.front().time_s) return knots_.front().arc_m;
  if (t >= knots_.back().time_s) return knots_.back().arc_m;
  // The last knot at or before t, then on towards the next.
  const auto after = std::upper_bound(knots_.begin(), knots_.end(), t, [](double v, const Knot& k) { return v < k.time_s; });
  const Knot& b = *after;
  const Knot& a = *(after - 1);
  if (b.time_s <= a.time_s) return b.arc_m;
  return a.arc_m + (b.arc_m - a.arc_m) * (t - a.time_s) / (b.time_s - a.time_s);
}

double RouteClock::time_at_arc(double arc) const {
  if (arc <= knots_.front().arc_m) return knots_.front().time_s;
  if (arc > knots_.back().arc_m) return knots_.back().time_s;
  const auto after = std::lower_bound(knots_.begin(), knots_.end(), arc, [](const Knot& k, double v) { return k.arc_m < v; });
  const Knot& b = *after;
  if (b.arc_m == arc || after == knots_.begin()) return b.time_s;
  const Knot& a = *(after - 1);
  return a.time_s + (b.time_s - a.time_s) * (arc - a.arc_m) / (b.arc_m - a.arc_m);
}

double RouteClock::time_leaving_arc(double arc) const {
  const auto after = std::upper_bound(knots_.begin(), knots_.end(), arc, [](double v, const Knot& k) { return v < k.arc_m; });
  if (after == knots_.begin()) return knots_.front().time_s;
  const Knot& a = *(after - 1);
  if (a.arc_m == arc || after == knots_.end()) return a.time_s;
  return time_at_arc(arc);
}

geometry::Point RouteClock::point_at(double arc) const {
  if (arc <= 0.0) return path_.front();
  if (arc >= arcs_.back()) return path_.back();
  const auto after = std::upper_bound(arcs_.begin(), arcs_.end(), arc);
  const std::size_t j = static_cast<std::size_t>(after - arcs_.begin());
  const double span = arcs_[j] - arcs_[j - 1];
  const double f = span > 0.0 ? (arc - arcs_[j - 1]) / span : 0.0;
  const geometry::Point a = path_[j - 1], b = path_[j];
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}

}  // namespace rescueplan
