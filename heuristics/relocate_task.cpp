#include "heuristics/relocate_task.h"

namespace rescueplan::heuristics {

bool RelocateTask::apply(Routes& routes, Rng& rng) {
  std::size_t total = 0;
  for (const auto& r : routes) total += r.size();
  if (routes.size() < 2 || total == 0) return false;
  // The k-th task over all routes, uniformly.
  std::size_t k = rng.below(static_cast<std::uint64_t>(total));
  std::size_t from = 0;
  while (k >= routes[from].size()) k -= routes[from++].size();
  const std::size_t task = routes[from][k];
  routes[from].erase(routes[from].begin() + static_cast<std::ptrdiff_t>(k));
  std::size_t to = rng.below(static_cast<std::uint64_t>(routes.size() - 1));
  if (to >= from) ++to;
  const std::size_t pos = rng.below(static_cast<std::uint64_t>(routes[to].size() + 1));
  routes[to].insert(routes[to].begin() + static_cast<std::ptrdiff_t>(pos), task);
  return true;
}

}  // namespace rescueplan::heuristics
