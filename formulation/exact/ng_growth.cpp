#include "formulation/exact/ng_growth.h"

#include <algorithm>

namespace rescueplan::exact::detail {
namespace {

bool holds(const std::vector<std::size_t>& hood, std::size_t task) {
  return std::find(hood.begin(), hood.end(), task) != hood.end();
}

}  // namespace

bool elementary(const std::vector<std::size_t>& route) {
  std::vector<std::size_t> sorted = route;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

std::vector<int> eligible_places(const std::vector<std::size_t>& eligible, std::size_t n) {
  std::vector<int> place(n, -1);
  for (std::size_t i = 0; i < eligible.size(); ++i) place[eligible[i]] = static_cast<int>(i);
  return place;
}

std::size_t forbid_cycles(Neighbourhoods& hoods, const std::vector<int>& place, const std::vector<std::size_t>& route,
                          std::size_t cap) {
  if (std::any_of(route.begin(), route.end(), [&](std::size_t t) { return place[t] < 0; })) return 0;
  const auto hood_of = [&](std::size_t t) -> std::vector<std::size_t>& { return hoods[static_cast<std::size_t>(place[t])]; };
  std::size_t added = 0;
  for (std::size_t q = 1; q < route.size(); ++q) {
    std::size_t p = q;
    while (p > 0 && route[p - 1] != route[q]) --p;
    if (p == 0) continue;  // the first visit of route[q]
    // The task must stay in memory through every task between its two visits.
    const std::size_t repeated = route[q];
    bool room = true;
    for (std::size_t k = p; k < q && room; ++k) room = hood_of(route[k]).size() < cap || holds(hood_of(route[k]), repeated);
    if (!room) continue;
    for (std::size_t k = p; k < q; ++k)
      if (!holds(hood_of(route[k]), repeated)) {
        hood_of(route[k]).push_back(repeated);
        ++added;
      }
  }
  return added;
}

bool ng_route_allowed(const Neighbourhoods& hoods, const std::vector<int>& place, const std::vector<std::size_t>& route) {
  std::vector<std::size_t> memory;
  for (std::size_t t : route) {
    if (holds(memory, t)) return false;
    if (place[t] < 0) return true;  // not a route the pricer made (those keep to the eligible tasks)
    const std::vector<std::size_t>& hood = hoods[static_cast<std::size_t>(place[t])];
    std::vector<std::size_t> kept{t};
    for (std::size_t m : memory)
      if (holds(hood, m)) kept.push_back(m);
    memory = std::move(kept);
  }
  return true;
}

}  // namespace rescueplan::exact::detail
