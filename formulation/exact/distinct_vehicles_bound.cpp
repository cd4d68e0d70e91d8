#include "formulation/exact/distinct_vehicles_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/exact/serves_alone.h"

namespace rescueplan::exact::detail {
namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

// The distinct-vehicles bound (makespan), docs/exact.md: for a task set I, either two tasks of I share a
// vehicle (makespan >= the least pair duration over I, in one sortie or, where the type may fly several, in
// two with the turnaround between) or they are all on distinct vehicles (makespan >= the
// least T at which I can be matched to distinct vehicles able to serve each alone within T). Sets are found
// greedily as independent sets of the "can share a route within T" graph that violate Hall's condition;
// singletons give the round-trip bound, so the result is never below it.
double distinct_vehicles_bound(const std::vector<TypeData>& types, const std::vector<Task>& tasks, double floor) {
  const std::size_t n = tasks.size(), nk = types.size();
  if (n == 0 || nk == 0 || nk > 16) return floor;
  std::vector<double> alone(n * nk, inf);  // alone[i * nk + k]: duration of i's round trip on type k
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nk; ++k) {
      const TypeData& t = types[k];
      if (detail::serves_alone(t.closed, t.type->payload_kg, t.type->range_m, tasks[i], i))
        alone[i * nk + k] = (t.closed(0, i + 1) + t.closed(i + 1, 0)) / t.type->speed_mps + tasks[i].service_time_s;
    }
  std::vector<double> pair(n * n, inf);  // least duration of any vehicle serving both i and j
  std::vector<double> thresholds;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double best = inf;
      for (std::size_t k = 0; k < nk; ++k) {
        const TypeData& t = types[k];
        best = std::min(best, pair_tour(t, tasks, i, j) / t.type->speed_mps + tasks[i].service_time_s + tasks[j].service_time_s);
        // A vehicle that may fly two sorties can serve them one per sortie, the turnaround between.
        if (t.type->sorties > 1) best = std::min(best, alone[i * nk + k] + alone[j * nk + k] + t.type->turnaround_s);
      }
      pair[i * n + j] = pair[j * n + i] = best;
      if (std::isfinite(best) && best >= floor) thresholds.push_back(best);
    }
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  const std::size_t subsets = std::size_t{1} << nk;
  std::vector<double> capacity(subsets, 0.0);
  for (std::size_t q = 1; q < subsets; ++q)
    for (std::size_t k = 0; k < nk; ++k)
      if (q >> k & 1) capacity[q] += std::min<double>(types[k].type->count, static_cast<double>(n));
  // Which types can serve i alone within T, as a bit set.
  const auto servers = [&](std::size_t i, double T) {
    std::size_t q = 0;
    for (std::size_t k = 0; k < nk; ++k)
      if (alone[i * nk + k] <= T) q |= std::size_t{1} << k;
    return q;
  };
  // Hall's condition for matching `set` to distinct vehicles of types able to serve each task alone within T.
  const auto matchable = [&](const std::vector<std::size_t>& set, double T) {
    std::vector<double> within(subsets, 0.0);  // tasks whose servers lie inside q
    for (std::size_t i : set) {
      const std::size_t own = servers(i, T);
      for (std::size_t q = 0; q < subsets; ++q)
        if ((own & ~q) == 0) within[q] += 1.0;
    }
    for (std::size_t q = 0; q < subsets; ++q)
      if (within[q] > capacity[q]) return false;
    return true;
  };
  // The value a set proves: min(least pair duration inside it, least T at which it is matchable).
  const auto proven = [&](const std::vector<std::size_t>& set) {
    double least_pair = inf;
    for (std::size_t a = 0; a < set.size(); ++a)
      for (std::size_t b = a + 1; b < set.size(); ++b) least_pair = std::min(least_pair, pair[set[a] * n + set[b]]);
    std::vector<double> candidates;
    for (std::size_t i : set)
      for (std::size_t k = 0; k < nk; ++k)
        if (alone[i * nk + k] < least_pair) candidates.push_back(alone[i * nk + k]);
    std::sort(candidates.begin(), candidates.end());
    for (double T : candidates)
      if (matchable(set, T)) return T;
    return least_pair;
  };
  double best = floor;
  constexpr int kMaxThresholds = 32;
  int tries = 0;
  for (std::size_t i = 0; i < n; ++i) best = std::max(best, proven({i}));  // the round trips, summed as `floor` is
  for (double T : thresholds) {
    if (T < best) continue;  // a set independent at T proves more than T only; nothing to gain below best
    // A set larger than its capacity proves more than T, so each threshold tried either raises best above
    // it or finds no such set. Then the search stops: above T the graph has more edges and the pools are no
    // larger, so larger sets are not to be expected, and trying every one of the n^2 / 2 pair values took
    // hours at 1,000 tasks. For the same reason at most kMaxThresholds raise it (each try costs O(n^2)
    // for the degrees). Stopping early only weakens the bound; it stays valid.
    if (tries++ == kMaxThresholds) break;
    bool found = false;
    for (std::size_t q = 0; q < subsets; ++q) {
      // Candidates: tasks served alone within T by types in q only; greedy independent set, least degree first.
      std::vector<std::size_t> pool;
      for (std::size_t i = 0; i < n; ++i)
        if ((servers(i, T) & ~q) == 0) pool.push_back(i);
      if (static_cast<double>(pool.size()) <= capacity[q]) continue;
      std::vector<int> degree(n, 0);
      for (std::size_t a : pool)
        for (std::size_t b : pool)
          if (a != b && pair[a * n + b] <= T) ++degree[a];
      std::stable_sort(pool.begin(), pool.end(), [&](std::size_t a, std::size_t b) { return degree[a] < degree[b]; });
      std::vector<std::size_t> set;
      for (std::size_t a : pool) {
        bool free = true;
        for (std::size_t b : set)
          if (pair[a * n + b] <= T) free = false;
        if (free) set.push_back(a);
      }
      if (static_cast<double>(set.size()) > capacity[q]) {
        best = std::max(best, proven(set));
        found = true;
      }
    }
    if (!found) break;
  }
  // Lowered by 1e-12 relative: a route's duration may be summed in another order than the pair's here.
  return std::max(floor, best * (1.0 - 1e-12));
}

}  // namespace rescueplan::exact::detail
