#include "formulation/constructive_check.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "formulation/route_cost.h"

namespace rescueplan {

std::vector<std::vector<std::size_t>> servable_types(const Instance& instance, const TravelMatrices& travel) {
  std::vector<std::vector<std::size_t>> result(instance.num_tasks());
  for (std::size_t t = 0; t < instance.num_tasks(); ++t)
    for (std::size_t k = 0; k < instance.vehicle_types().size(); ++k) {
      const VehicleType& type = instance.vehicle_types()[k];
      const DistanceMatrix& m = travel.of(type.kind);
      const double round_trip = m(0, t + 1) + m(t + 1, 0);
      if (type.count > 0 && instance.tasks()[t].demand_kg <= type.payload_kg && round_trip <= type.range_m)
        result[t].push_back(k);
    }
  return result;
}

ConstructiveResult constructive_assignment(const Instance& instance, const TravelMatrices& travel) {
  const auto& vehicles = instance.vehicles();
  ConstructiveResult result;
  result.routes.assign(vehicles.size(), {});
  std::vector<double> load(vehicles.size(), 0.0);

  std::vector<std::size_t> order(instance.num_tasks());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return instance.tasks()[a].demand_kg > instance.tasks()[b].demand_kg;
  });

  for (std::size_t t : order) {
    const Task& task = instance.tasks()[t];
    double best_added = std::numeric_limits<double>::infinity();
    std::size_t best_vehicle = 0, best_position = 0;
    std::vector<bool> tried_empty_type(instance.vehicle_types().size(), false);
    for (std::size_t v = 0; v < vehicles.size(); ++v) {
      const VehicleType& type = instance.vehicle_types()[vehicles[v].type];
      auto& route = result.routes[v];
      if (route.empty()) {
        if (tried_empty_type[vehicles[v].type]) continue;
        tried_empty_type[vehicles[v].type] = true;
      }
      if (load[v] + task.demand_kg > type.payload_kg) continue;
      const DistanceMatrix& m = travel.of(type.kind);
      const double before = route_length(m, route);
      for (std::size_t pos = 0; pos <= route.size(); ++pos) {
        auto candidate = route;
        candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(pos), t);
        const double after = route_length(m, candidate);
        if (after > type.range_m) continue;
        if (after - before < best_added) {
          best_added = after - before;
          best_vehicle = v;
          best_position = pos;
        }
      }
    }
    if (!std::isfinite(best_added)) {
      result.feasible = false;
      result.reason = "no vehicle left can serve " + task.id + " within payload and range";
      return result;
    }
    auto& route = result.routes[best_vehicle];
    route.insert(route.begin() + static_cast<std::ptrdiff_t>(best_position), t);
    load[best_vehicle] += task.demand_kg;
  }
  result.feasible = true;
  return result;
}

ConstructiveResult constructive_assignment(const Instance& instance) {
  return constructive_assignment(instance, travel_matrices(instance, DistanceModel::geodesic));
}

}  // namespace rescueplan
