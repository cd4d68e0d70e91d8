#include "replanning/carried_order.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "formulation/tolerance.h"

namespace rescueplan::replanning {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Geodesic distances: index 0 the start, 1..n the tasks, n + 1 the base; inf where there is no way. One
// matrix (a graph search per point) rather than a search per pair: a third of a greedy replan's time went
// to the pairs.
std::vector<std::vector<double>> distances(const KindGeometry& geometry, const CarriedLeg& leg, const std::vector<Task>& tasks) {
  std::vector<geometry::Point> at{leg.from};
  for (const Task& t : tasks) at.push_back(t.position);
  at.push_back(leg.base);
  const DistanceMatrix m = geometry.paths().distance_matrix(at);
  std::vector<std::vector<double>> d(at.size(), std::vector<double>(at.size(), 0.0));
  for (std::size_t i = 0; i < at.size(); ++i)
    for (std::size_t j = 0; j < at.size(); ++j)
      if (i != j) d[i][j] = m.reachable(i, j) ? m(i, j) : inf;
  return d;
}

// The walk both ask for: the arrivals (in `order`) and the length, home included.
CarriedFlight walk(const std::vector<std::vector<double>>& d, const CarriedLeg& leg, const std::vector<Task>& tasks,
                   const std::vector<std::size_t>& order) {
  CarriedFlight f;
  f.arrival_s.assign(tasks.size(), inf);
  double t = leg.from_s;
  std::size_t at = 0;
  for (std::size_t k : order) {
    f.length_m += d[at][k + 1];
    t = std::max(t + d[at][k + 1] / leg.speed_mps, tasks[k].release_s);
    f.arrival_s[k] = t;
    t += tasks[k].service_time_s;
    at = k + 1;
  }
  f.length_m += d[at][tasks.size() + 1];
  return f;
}

struct Flown {
  double objective = 0.0;
  double length_m = 0.0;
  std::vector<bool> late;
};

Flown fly(const std::vector<std::vector<double>>& d, const CarriedLeg& leg, const std::vector<Task>& tasks,
          const std::vector<std::size_t>& order, Objective objective) {
  const CarriedFlight w = walk(d, leg, tasks, order);
  Flown f;
  f.length_m = w.length_m;
  f.late.assign(tasks.size(), false);
  for (std::size_t k : order) {
    f.objective += tasks[k].priority * w.arrival_s[k];
    f.late[k] = !within_limit(w.arrival_s[k], tasks[k].deadline_s);
  }
  if (objective != Objective::latency) f.objective = f.length_m;
  return f;
}

// The best order by dynamic programming over (tasks reached, last one).
std::vector<std::size_t> best_order(const std::vector<std::vector<double>>& d, const CarriedLeg& leg, const std::vector<Task>& tasks,
                                    Objective objective) {
  const std::size_t n = tasks.size(), full = (std::size_t{1} << n) - 1;
  std::vector<double> unreached(full + 1, 0.0);  // the priorities of the tasks outside each set
  for (std::size_t s = 0; s <= full; ++s)
    for (std::size_t k = 0; k < n; ++k)
      if (!(s >> k & 1)) unreached[s] += tasks[k].priority;
  // A leg into j after set `before`, from i (0: the start): its time weighs by every task not yet reached.
  const auto leg_cost = [&](std::size_t before, std::size_t i, std::size_t j) {
    if (objective != Objective::latency) return d[i][j + 1];
    const double dwell = i == 0 ? 0.0 : tasks[i - 1].service_time_s;
    return (dwell + d[i][j + 1] / leg.speed_mps) * unreached[before];
  };
  std::vector<std::vector<double>> cost(full + 1, std::vector<double>(n, inf));
  std::vector<std::vector<std::size_t>> from(full + 1, std::vector<std::size_t>(n, n));
  for (std::size_t j = 0; j < n; ++j) cost[std::size_t{1} << j][j] = leg_cost(0, 0, j);
  for (std::size_t s = 1; s <= full; ++s)
    for (std::size_t j = 0; j < n; ++j) {
      if (!(s >> j & 1) || cost[s][j] == inf) continue;
      for (std::size_t k = 0; k < n; ++k) {
        if (s >> k & 1) continue;
        const std::size_t t = s | std::size_t{1} << k;
        const double c = cost[s][j] + leg_cost(s, j + 1, k);
        if (c < cost[t][k]) cost[t][k] = c, from[t][k] = j;
      }
    }
  std::size_t last = 0;
  double best = inf;
  for (std::size_t j = 0; j < n; ++j) {
    const double c = cost[full][j] + (objective == Objective::latency ? 0.0 : d[j + 1][n + 1]);
    if (c < best) best = c, last = j;
  }
  std::vector<std::size_t> order;
  for (std::size_t s = full, j = last; j < n;) {
    order.push_back(j);
    const std::size_t prev = from[s][j];
    s &= ~(std::size_t{1} << j);
    j = prev;
  }
  return {order.rbegin(), order.rend()};
}

}  // namespace

CarriedFlight fly_carried(const KindGeometry& geometry, const CarriedLeg& leg, const std::vector<Task>& tasks,
                          const std::vector<std::size_t>& order) {
  return walk(distances(geometry, leg, tasks), leg, tasks, order);
}

std::vector<std::size_t> carried_order(const KindGeometry& geometry, const CarriedLeg& leg, const std::vector<Task>& tasks,
                                       Objective objective) {
  std::vector<std::size_t> planned(tasks.size());
  std::iota(planned.begin(), planned.end(), std::size_t{0});
  if (tasks.size() < 2 || tasks.size() > max_carried_exact) return planned;
  // A wait for a release breaks the leg-by-leg sum the latency DP relies on.
  if (objective == Objective::latency &&
      std::any_of(tasks.begin(), tasks.end(), [&](const Task& t) { return t.release_s > leg.from_s; }))
    return planned;
  const std::vector<std::vector<double>> d = distances(geometry, leg, tasks);
  const std::vector<std::size_t> best = best_order(d, leg, tasks, objective);
  if (best.size() != tasks.size()) return planned;
  const Flown was = fly(d, leg, tasks, planned, objective), now = fly(d, leg, tasks, best, objective);
  if (!(now.objective < was.objective * (1.0 - 1e-12))) return planned;
  if (!within_limit(now.length_m, leg.range_left_m) && now.length_m > was.length_m) return planned;
  for (std::size_t k = 0; k < tasks.size(); ++k)
    if (now.late[k] && !was.late[k]) return planned;
  return best;
}

}  // namespace rescueplan::replanning
