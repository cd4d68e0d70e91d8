#include "validation/separation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>

namespace rescueplan::validation {
namespace {

// Position along a path at times that only increase, in time linear in the path's points overall (a binary
// search per moment made the separation check the largest cost of validating a 1,000-task plan).
class Cursor {
 public:
  explicit Cursor(const TimedPath& p) : p_(p) {}
  geometry::Point at(double t) {
    if (t <= p_.times.front()) return p_.points.front();
    if (t >= p_.times.back()) return p_.points.back();
    while (p_.times[next_] <= t) ++next_;  // the first time after t, as upper_bound finds it
    const double t0 = p_.times[next_ - 1], t1 = p_.times[next_];
    const double s = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    return p_.points[next_ - 1] + s * (p_.points[next_] - p_.points[next_ - 1]);
  }

 private:
  const TimedPath& p_;
  std::size_t next_ = 0;
};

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
  // Both time lists are sorted: merged, not sorted again.
  const auto inside = [&](const std::vector<double>& times) {
    return std::pair{std::upper_bound(times.begin(), times.end(), start), std::lower_bound(times.begin(), times.end(), end)};
  };
  const auto [a0, a1] = inside(a.times);
  const auto [b0, b1] = inside(b.times);
  std::vector<double> cuts;
  cuts.reserve(static_cast<std::size_t>((a1 - a0) + (b1 - b0)) + 2);
  cuts.push_back(start);
  std::merge(a0, a1, b0, b1, std::back_inserter(cuts));
  cuts.push_back(end);
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  Cursor at_a(a), at_b(b);

  bool in_conflict = false;
  Approach worst;
  geometry::Point pa1, pb1;  // the positions at the previous cut's end, the next piece's start
  for (std::size_t i = 1; i < cuts.size(); ++i) {
    const double t0 = cuts[i - 1], t1 = cuts[i];
    // On [t0, t1] both move linearly: the gap d(t) = d0 + s * dd, minimised in closed form.
    const geometry::Point pa0 = i == 1 ? at_a.at(t0) : pa1, pb0 = i == 1 ? at_b.at(t0) : pb1;
    pa1 = at_a.at(t1);
    pb1 = at_b.at(t1);
    const geometry::Point d0 = pa0 - pb0, dd = (pa1 - pb1) - d0;
    const double denom = geometry::dot(dd, dd);
    const double s = denom > 0.0 ? std::clamp(-geometry::dot(d0, dd) / denom, 0.0, 1.0) : 0.0;
    const double t = t0 + s * (t1 - t0);
    const geometry::Point pa = pa0 + s * (pa1 - pa0), pb = pb0 + s * (pb1 - pb0);
    // Squared distances first: the square roots cost more than the rest, and most pieces are far apart.
    const geometry::Point d = pa - pb;
    const bool close = geometry::dot(d, d) < threshold_m * threshold_m;
    if (close && geometry::distance(pa, base) > base_zone_m && geometry::distance(pb, base) > base_zone_m) {
      const double gap = geometry::distance(pa, pb);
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

namespace {

// One piece of a path in one grid cell, over the time the vehicle spends on the piece.
struct CellPiece {
  std::int64_t cx = 0, cy = 0;
  std::size_t path = 0;
  double t0 = 0.0, t1 = 0.0;
};

// Cuts a path into pieces no wider or taller than `max_extent` (segments longer than that are cut at
// interpolated points, the time interpolated alike, as the vehicle moves) and hands each piece that leaves
// the base zone to `emit` as its bounding box and time span.
template <class Emit>
void pieces_of(const TimedPath& p, geometry::Point base, double zone, double max_extent, Emit emit) {
  if (p.points.empty()) return;
  geometry::Point lo = p.points.front(), hi = lo;
  double t0 = p.times.front(), t1 = t0;
  bool away = geometry::distance(lo, base) > zone;
  const auto flush = [&] {
    if (away) emit(lo, hi, t0, t1);
  };
  const auto start = [&](geometry::Point a, double ta) {
    lo = hi = a;
    t0 = t1 = ta;
    away = geometry::distance(a, base) > zone;
  };
  for (std::size_t i = 1; i < p.points.size(); ++i) {
    const geometry::Point a = p.points[i - 1], b = p.points[i];
    const double ta = p.times[i - 1], tb = p.times[i];
    const double len = geometry::distance(a, b);
    const auto cuts = static_cast<std::size_t>(std::max(1.0, std::ceil(len / max_extent)));
    geometry::Point prev = a;
    double tprev = ta;
    for (std::size_t k = 1; k <= cuts; ++k) {
      const double s = static_cast<double>(k) / static_cast<double>(cuts);
      const geometry::Point q = k == cuts ? b : a + s * (b - a);
      const double tq = k == cuts ? tb : ta + s * (tb - ta);
      if (std::max(hi.x, q.x) - std::min(lo.x, q.x) > max_extent || std::max(hi.y, q.y) - std::min(lo.y, q.y) > max_extent) {
        flush();  // q would make the piece too large: a new piece starts where the last one ended
        start(prev, tprev);
      }
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
      t1 = tq;
      away = away || geometry::distance(q, base) > zone;  // a disc is convex: a piece with every point in it stays in it
      prev = q;
      tprev = tq;
    }
  }
  flush();
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(const std::vector<const TimedPath*>& paths,
                                                                 geometry::Point base, double base_zone_m,
                                                                 double threshold_m) {
  // Cells several thresholds wide keep a vehicle in few cells; pieces half a cell across touch at most four.
  const double cell = std::max(4.0 * threshold_m, 200.0);
  // Two positions closer than the threshold have their midpoint within half of it of each, in each
  // coordinate; the millimetre covers the rounding of interpolated points.
  const double grow = 0.5 * threshold_m + 1e-3;
  std::vector<CellPiece> pieces;
  for (std::size_t k = 0; k < paths.size(); ++k)
    pieces_of(*paths[k], base, base_zone_m, 0.5 * cell, [&](geometry::Point lo, geometry::Point hi, double t0, double t1) {
      const auto x0 = static_cast<std::int64_t>(std::floor((lo.x - grow) / cell));
      const auto x1 = static_cast<std::int64_t>(std::floor((hi.x + grow) / cell));
      const auto y0 = static_cast<std::int64_t>(std::floor((lo.y - grow) / cell));
      const auto y1 = static_cast<std::int64_t>(std::floor((hi.y + grow) / cell));
      for (std::int64_t cx = x0; cx <= x1; ++cx)
        for (std::int64_t cy = y0; cy <= y1; ++cy) pieces.push_back({cx, cy, k, t0, t1});
    });
  std::sort(pieces.begin(), pieces.end(), [](const CellPiece& a, const CellPiece& b) {
    if (a.cx != b.cx) return a.cx < b.cx;
    if (a.cy != b.cy) return a.cy < b.cy;
    if (a.t0 != b.t0) return a.t0 < b.t0;
    return a.path < b.path;
  });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<const CellPiece*> active;  // pieces of the current cell whose time span may still overlap
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const CellPiece& p = pieces[i];
    if (i == 0 || p.cx != pieces[i - 1].cx || p.cy != pieces[i - 1].cy) active.clear();
    std::erase_if(active, [&](const CellPiece* a) { return a->t1 < p.t0; });
    for (const CellPiece* a : active)
      if (a->path != p.path) pairs.emplace_back(std::min(a->path, p.path), std::max(a->path, p.path));
    active.push_back(&p);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

std::vector<std::pair<std::size_t, std::size_t>> pairs_to_compare(const std::vector<const TimedPath*>& paths,
                                                                  geometry::Point base, double base_zone_m,
                                                                  double threshold_m) {
  // close_approaches walks both paths once: all pairs cost about paths x points piece visits.
  constexpr std::size_t all_pairs_work = 50'000;
  std::size_t points = 0;
  for (const TimedPath* p : paths) points += p->points.size();
  if (paths.size() * points > all_pairs_work) return candidate_pairs(paths, base, base_zone_m, threshold_m);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j)
      if (!paths[i]->points.empty() && !paths[j]->points.empty()) pairs.emplace_back(i, j);
  return pairs;
}

}  // namespace rescueplan::validation
