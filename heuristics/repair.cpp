#include "heuristics/repair.h"

#include <algorithm>
#include <limits>

#include "formulation/route_cost.h"
#include "formulation/tolerance.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// Index in `route` of the task whose removal leaves the shortest route (ties: the earlier task).
std::size_t best_removal(const DistanceMatrix& m, const std::vector<std::size_t>& route) {
  std::size_t best = 0;
  double best_length = infinity;
  std::vector<std::size_t> without;
  for (std::size_t i = 0; i < route.size(); ++i) {
    without.assign(route.begin(), route.end());
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    const double length = route_length(m, without);
    if (length < best_length) {
      best_length = length;
      best = i;
    }
  }
  return best;
}

std::size_t heaviest(const Instance& instance, const std::vector<std::size_t>& route) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < route.size(); ++i)
    if (instance.tasks()[route[i]].demand_kg > instance.tasks()[route[best]].demand_kg) best = i;
  return best;
}

struct Insertion {
  std::size_t vehicle = 0;
  std::size_t pos = 0;
  double delta = infinity;
  bool found = false;
};

// Cheapest insertion of `task`; `must_fit`: only where the route keeps payload and range; `carriable`: only
// vehicles whose payload can take the task alone.
Insertion cheapest_insertion(const Instance& instance, const TravelMatrices& travel, const Routes& routes,
                             std::size_t task, bool must_fit, bool carriable) {
  Insertion best;
  const double demand = instance.tasks()[task].demand_kg;
  for (std::size_t v = 0; v < routes.size(); ++v) {
    const VehicleType& type = type_of(instance, v);
    if (carriable && !within_limit(demand, type.payload_kg)) continue;
    const bool mission = type.sorties > 1 || instance.has_deadlines();
    if (must_fit && !mission && !within_limit(route_load(instance, routes[v]) + demand, type.payload_kg)) continue;
    const DistanceMatrix& m = matrix_of(instance, travel, v);
    const double length = route_length(m, routes[v]);
    std::vector<std::size_t> with;
    for (std::size_t pos = 0; pos <= routes[v].size(); ++pos) {
      const double delta = insertion_delta(m, routes[v], pos, task);
      if (must_fit && !mission && !within_limit(length + delta, type.range_m)) continue;
      if (must_fit && mission) {
        if (best.found && !(delta < best.delta)) continue;  // only a better place is worth the cut's test
        with.assign(routes[v].begin(), routes[v].end());
        with.insert(with.begin() + static_cast<std::ptrdiff_t>(pos), task);
        if (!route_fits(instance, travel, v, with)) continue;
      }
      if (!best.found || delta < best.delta) best = {v, pos, delta, true};
    }
  }
  return best;
}

}  // namespace

bool repair_routes(const Instance& instance, const TravelMatrices& travel, Routes& routes) {
  std::vector<std::size_t> removed;
  const bool mission = instance.has_multiple_sorties() || instance.has_deadlines();
  for (std::size_t v = 0; v < routes.size(); ++v) {
    const VehicleType& type = type_of(instance, v);
    const DistanceMatrix& m = matrix_of(instance, travel, v);
    auto& route = routes[v];
    while (!route.empty() && !mission && !within_limit(route_load(instance, route), type.payload_kg)) {
      const std::size_t i = heaviest(instance, route);
      removed.push_back(route[i]);
      route.erase(route.begin() + static_cast<std::ptrdiff_t>(i));
    }
    while (!route.empty() && !within_limit(route_length(m, route), type.range_m) && !mission) {
      const std::size_t i = best_removal(m, route);
      removed.push_back(route[i]);
      route.erase(route.begin() + static_cast<std::ptrdiff_t>(i));
    }
    // With several sorties or deadlines: remove until some cut into sorties keeps every rule.
    while (!route.empty() && mission && !route_fits(instance, travel, v, route)) {
      const std::size_t i = best_removal(m, route);
      removed.push_back(route[i]);
      route.erase(route.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
  if (removed.empty()) return true;

  std::stable_sort(removed.begin(), removed.end(), [&](std::size_t a, std::size_t b) {
    return instance.tasks()[a].demand_kg > instance.tasks()[b].demand_kg;
  });
  bool feasible = true;
  for (std::size_t task : removed) {
    Insertion at = cheapest_insertion(instance, travel, routes, task, true, true);
    if (!at.found) {
      feasible = false;
      at = cheapest_insertion(instance, travel, routes, task, false, true);
      if (!at.found) at = cheapest_insertion(instance, travel, routes, task, false, false);
    }
    auto& route = routes[at.vehicle];
    route.insert(route.begin() + static_cast<std::ptrdiff_t>(at.pos), task);
  }
  return feasible && all_routes_fit(instance, travel, routes);
}

}  // namespace rescueplan::heuristics
