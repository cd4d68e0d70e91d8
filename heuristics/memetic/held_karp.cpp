#include "heuristics/memetic/held_karp.h"

#include <limits>
#include <stdexcept>

namespace rescueplan::heuristics::memetic {

std::vector<std::size_t> held_karp_order(const DistanceMatrix& m, std::span<const std::size_t> nodes) {
  const std::size_t k = nodes.size();
  if (k > held_karp_max_nodes) throw std::invalid_argument("held_karp_order: more than 16 nodes");
  if (k <= 1) return {nodes.begin(), nodes.end()};
  constexpr double inf = std::numeric_limits<double>::infinity();
  const std::size_t full = (std::size_t{1} << k) - 1;
  // cost[mask * k + last]: shortest path from the base through the nodes of mask, ending at node `last`.
  std::vector<double> cost((full + 1) * k, inf);
  std::vector<unsigned char> parent((full + 1) * k, 0);
  for (std::size_t i = 0; i < k; ++i) cost[(std::size_t{1} << i) * k + i] = m(0, nodes[i]);
  for (std::size_t mask = 1; mask <= full; ++mask) {
    for (std::size_t last = 0; last < k; ++last) {
      if (!(mask & (std::size_t{1} << last))) continue;
      const double c = cost[mask * k + last];
      if (c == inf) continue;
      for (std::size_t next = 0; next < k; ++next) {
        if (mask & (std::size_t{1} << next)) continue;
        const std::size_t to = (mask | (std::size_t{1} << next)) * k + next;
        const double nc = c + m(nodes[last], nodes[next]);
        if (nc < cost[to]) {
          cost[to] = nc;
          parent[to] = static_cast<unsigned char>(last);
        }
      }
    }
  }
  std::size_t last = 0;
  double best = inf;
  for (std::size_t i = 0; i < k; ++i) {
    const double c = cost[full * k + i] + m(nodes[i], 0);
    if (c < best) {
      best = c;
      last = i;
    }
  }
  if (best == inf) return {nodes.begin(), nodes.end()};
  std::vector<std::size_t> order(k);
  std::size_t mask = full;
  for (std::size_t pos = k; pos-- > 0;) {
    order[pos] = nodes[last];
    const std::size_t prev = parent[mask * k + last];
    mask &= ~(std::size_t{1} << last);
    last = prev;
  }
  return order;
}

}  // namespace rescueplan::heuristics::memetic
