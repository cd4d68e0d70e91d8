#include "heuristics/reverse_within_route.h"

#include <algorithm>

namespace rescueplan::heuristics {

bool ReverseWithinRoute::apply(Routes& routes, Rng& rng) {
  std::vector<std::size_t> long_routes;
  for (std::size_t v = 0; v < routes.size(); ++v)
    if (routes[v].size() >= 2) long_routes.push_back(v);
  if (long_routes.empty()) return false;
  auto& route = routes[long_routes[rng.below(static_cast<std::uint64_t>(long_routes.size()))]];
  std::size_t i = rng.below(static_cast<std::uint64_t>(route.size()));
  std::size_t j = rng.below(static_cast<std::uint64_t>(route.size() - 1));
  if (j >= i) ++j;
  if (i > j) std::swap(i, j);
  std::reverse(route.begin() + static_cast<std::ptrdiff_t>(i), route.begin() + static_cast<std::ptrdiff_t>(j) + 1);
  return true;
}

}  // namespace rescueplan::heuristics
