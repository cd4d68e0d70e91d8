#include "validation/separation.h"

#include <algorithm>
#include <cmath>

namespace rescueplan::validation {
namespace {

geometry::Point position_at(const TimedPath& p, double t) {
  if (t <= p.times.front()) return p.points.front();
  if (t >= p.times.back()) return p.points.back();
  const auto it = std::upper_bound(p.times.begin(), p.times.end(), t);
  const std::size_t j = static_cast<std::size_t>(it - p.times.begin());
  const double t0 = p.times[j - 1], t1 = p.times[j];
  const double s = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
  return p.points[j - 1] + s * (p.points[j] - p.points[j - 1]);
}

}  // namespace

TimedPath timed_path(const Instance& instance, const Route& route) {
  TimedPath p;
  const auto v = instance.vehicle_index(route.vehicle);
  if (!v || route.path.empty()) return p;
  p.points = route.path;
  if (route.times && route.times->size() == route.path.size()) {
    p.times = *route.times;
    for (std::size_t i = 1; i < p.times.size(); ++i) p.times[i] = std::max(p.times[i], p.times[i - 1]);
    return p;
  }
  const double speed = instance.vehicle_types()[instance.vehicles()[*v].type].speed_mps;
  // Service is spent at the first path point that reaches each task, in order.
  std::size_t next_task = 0;
  double t = 0.0;
  std::vector<geometry::Point> points;
  for (std::size_t i = 0; i < route.path.size(); ++i) {
    if (i > 0) t += geometry::distance(route.path[i - 1], route.path[i]) / speed;
    points.push_back(route.path[i]);
    p.times.push_back(t);
    while (next_task < route.tasks.size()) {
      const auto k = instance.task_index(route.tasks[next_task]);
      if (!k || geometry::distance(instance.tasks()[*k].position, route.path[i]) > 1e-3) break;
      const double service = instance.tasks()[*k].service_time_s;
      if (service > 0.0) {
        t += service;
        points.push_back(route.path[i]);
        p.times.push_back(t);
      }
      ++next_task;
    }
  }
  p.points = std::move(points);
  return p;
}

std::vector<Approach> close_approaches(const TimedPath& a, const TimedPath& b, geometry::Point base, double base_zone_m,
                                       double threshold_m) {
  std::vector<Approach> found;
  if (a.points.empty() || b.points.empty()) return found;
  const double start = std::max(a.times.front(), b.times.front());
  const double end = std::min(a.times.back(), b.times.back());
  if (!(end > start)) return found;
  std::vector<double> cuts{start, end};
  for (double t : a.times) if (t > start && t < end) cuts.push_back(t);
  for (double t : b.times) if (t > start && t < end) cuts.push_back(t);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  bool in_conflict = false;
  Approach worst;
  for (std::size_t i = 1; i < cuts.size(); ++i) {
    const double t0 = cuts[i - 1], t1 = cuts[i];
    // On [t0, t1] both move linearly: the gap d(t) = d0 + s * dd, minimised in closed form.
    const geometry::Point a0 = position_at(a, t0), a1 = position_at(a, t1);
    const geometry::Point b0 = position_at(b, t0), b1 = position_at(b, t1);
    const geometry::Point d0 = a0 - b0, dd = (a1 - b1) - d0;
    const double denom = geometry::dot(dd, dd);
    const double s = denom > 0.0 ? std::clamp(-geometry::dot(d0, dd) / denom, 0.0, 1.0) : 0.0;
    const double t = t0 + s * (t1 - t0);
    const geometry::Point pa = a0 + s * (a1 - a0), pb = b0 + s * (b1 - b0);
    const double gap = geometry::distance(pa, pb);
    const bool away = geometry::distance(pa, base) > base_zone_m && geometry::distance(pb, base) > base_zone_m;
    if (gap < threshold_m && away) {
      if (!in_conflict || gap < worst.distance_m) worst = {t, gap};
      in_conflict = true;
    } else if (in_conflict) {
      found.push_back(worst);  // one warning per episode of closeness, at its closest moment
      in_conflict = false;
    }
  }
  if (in_conflict) found.push_back(worst);
  return found;
}

}  // namespace rescueplan::validation
