#include "heuristics/memetic/resequence_route.h"

#include <bit>
#include <cstdint>
#include <limits>

#include "formulation/exact/held_karp.h"
#include "formulation/route_cost.h"

namespace rescueplan::heuristics::memetic {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::size_t pull_max_tasks = 12;  // 4096 x 12 states; the local search stops at 10

// exact::held_karp's order for these task nodes, by the same comparisons in the same sequence, so the same
// order even among tours of equal length: held_karp pushes path(s, j) + m(j, k) into path(s + k, k) for s
// in increasing order and j increasing in s, keeping the first strict minimum; every candidate of
// path(t, k) comes from the one s = t - k, so pulling over j increasing in t - k compares the same sums in
// the same order. Faster because it walks only the set bits and needs no per-mask table beyond the paths
// (the memetic calls it on every short changed route at the end of every local search).
std::vector<std::size_t> pull_order(const DistanceMatrix& m, std::span<const std::size_t> nodes) {
  const std::size_t n = nodes.size();
  const std::size_t full = std::size_t{1} << n;
  double d[pull_max_tasks + 1][pull_max_tasks + 1];  // local 0 the base, k + 1 node k
  for (std::size_t i = 0; i <= n; ++i)
    for (std::size_t j = 0; j <= n; ++j) d[i][j] = m(i == 0 ? 0 : nodes[i - 1], j == 0 ? 0 : nodes[j - 1]);
  std::vector<double> path(full * n, inf);
  std::vector<std::uint8_t> parent(full * n, 0xff);
  for (std::size_t j = 0; j < n; ++j) path[(std::size_t{1} << j) * n + j] = d[0][j + 1];
  for (std::size_t t = 1; t < full; ++t) {
    if (std::has_single_bit(t)) continue;
    for (std::size_t kb = t; kb != 0; kb &= kb - 1) {
      const std::size_t k = static_cast<std::size_t>(std::countr_zero(kb));
      const std::size_t s = t & ~(std::size_t{1} << k);
      const double* row = &path[s * n];
      double best = inf;
      std::uint8_t from = 0xff;
      for (std::size_t jb = s; jb != 0; jb &= jb - 1) {
        const std::size_t j = static_cast<std::size_t>(std::countr_zero(jb));
        if (row[j] == inf) continue;
        const double cand = row[j] + d[j + 1][k + 1];
        if (cand < best) {
          best = cand;
          from = static_cast<std::uint8_t>(j);
        }
      }
      path[t * n + k] = best;
      parent[t * n + k] = from;
    }
  }
  const std::size_t all = full - 1;
  double best = inf;
  std::size_t last = n;
  for (std::size_t j = 0; j < n; ++j) {
    if (path[all * n + j] == inf) continue;
    const double back = path[all * n + j] + d[j + 1][0];
    if (back < best) {
      best = back;
      last = j;
    }
  }
  if (last == n) return {nodes.begin(), nodes.end()};  // no finite tour: keep the order
  std::vector<std::size_t> order(n);
  std::size_t mask = all, j = last;
  for (std::size_t pos = n; pos-- > 0;) {
    order[pos] = nodes[j];
    const std::uint8_t before = parent[mask * n + j];
    mask &= ~(std::size_t{1} << j);
    j = before;
  }
  return order;
}

}  // namespace

std::vector<std::size_t> ResequenceRoute::held_karp_order(const DistanceMatrix& m, std::span<const std::size_t> nodes) {
  if (!nodes.empty() && nodes.size() <= pull_max_tasks) return pull_order(m, nodes);
  std::vector<std::size_t> tasks(nodes.size());  // exact::held_karp speaks 0-based task indices
  for (std::size_t k = 0; k < nodes.size(); ++k) tasks[k] = nodes[k] - 1;
  const exact::Tour tour = exact::held_karp(m, tasks);
  if (tour.order.size() != nodes.size()) return {nodes.begin(), nodes.end()};  // no finite tour: keep the order
  std::vector<std::size_t> order;
  for (std::size_t t : tour.order) order.push_back(t + 1);
  return order;
}

std::vector<std::size_t> ResequenceRoute::optimal_order(const SearchSolution& s, std::size_t r) {
  const SearchRoute& route = s.route(r);
  return held_karp_order(route.matrix(), std::span<const std::size_t>(route.nodes.data() + 1, route.size()));
}

namespace {
double tour_length(const DistanceMatrix& m, const std::vector<std::size_t>& nodes) {
  if (nodes.empty()) return 0.0;
  double total = m(0, nodes.front()) + m(nodes.back(), 0);
  for (std::size_t i = 1; i < nodes.size(); ++i) total += m(nodes[i - 1], nodes[i]);
  return total;
}
}  // namespace

double ResequenceRoute::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t r) const {
  RouteStats st = s.route(r).stats();
  const double length = tour_length(s.route(r).matrix(), optimal_order(s, r));
  if (!(length < st.length_m)) return 0.0;
  st.length_m = length;
  return s.delta(ce, r, st);
}

void ResequenceRoute::apply(SearchSolution& s, std::size_t r) const {
  const std::vector<std::size_t> order = optimal_order(s, r);
  if (tour_length(s.route(r).matrix(), order) < s.route(r).stats().length_m) s.set_route(r, order);
}

}  // namespace rescueplan::heuristics::memetic
