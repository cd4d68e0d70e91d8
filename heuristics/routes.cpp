#include "heuristics/routes.h"

#include <cmath>
#include <limits>

#include "formulation/route_cost.h"
#include "formulation/sortie_schedule.h"
#include "formulation/tolerance.h"

namespace rescueplan::heuristics {

double insertion_delta(const DistanceMatrix& m, std::span<const std::size_t> route, std::size_t pos, std::size_t task) {
  const std::size_t before = pos == 0 ? 0 : route[pos - 1] + 1;
  const std::size_t after = pos == route.size() ? 0 : route[pos] + 1;
  const double added = m(before, task + 1) + m(task + 1, after);
  if (!std::isfinite(added)) return std::numeric_limits<double>::infinity();
  const double removed = route.empty() ? 0.0 : m(before, after);
  if (!std::isfinite(removed)) return std::numeric_limits<double>::infinity();
  return added - removed;
}

bool route_fits(const Instance& instance, const TravelMatrices& travel, std::size_t vehicle,
                std::span<const std::size_t> route) {
  const VehicleType& type = type_of(instance, vehicle);
  // With several sorties or deadlines, a route fits when some cut into sorties keeps every rule.
  if (type.sorties > 1 || instance.has_deadlines())
    return best_sortie_cut(instance, type, matrix_of(instance, travel, vehicle), route, Objective::makespan).has_value();
  if (!within_limit(route_load(instance, route), type.payload_kg)) return false;
  return within_limit(route_length(matrix_of(instance, travel, vehicle), route), type.range_m);
}

bool all_routes_fit(const Instance& instance, const TravelMatrices& travel, const Routes& routes) {
  for (std::size_t v = 0; v < routes.size(); ++v)
    if (!route_fits(instance, travel, v, routes[v])) return false;
  return true;
}

}  // namespace rescueplan::heuristics
