#include "heuristics/swap_between_vehicles.h"

#include <utility>

namespace rescueplan::heuristics {

bool SwapBetweenVehicles::apply(Routes& routes, Rng& rng) {
  std::vector<std::size_t> busy;
  for (std::size_t v = 0; v < routes.size(); ++v)
    if (!routes[v].empty()) busy.push_back(v);
  if (busy.size() < 2) return false;
  const std::size_t i = rng.below(static_cast<std::uint64_t>(busy.size()));
  std::size_t j = rng.below(static_cast<std::uint64_t>(busy.size() - 1));
  if (j >= i) ++j;
  auto& a = routes[busy[i]];
  auto& b = routes[busy[j]];
  std::swap(a[rng.below(static_cast<std::uint64_t>(a.size()))], b[rng.below(static_cast<std::uint64_t>(b.size()))]);
  return true;
}

}  // namespace rescueplan::heuristics
