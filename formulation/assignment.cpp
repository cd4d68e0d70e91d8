#include "formulation/assignment.h"

#include <algorithm>
#include <fmt/format.h>

#include "formulation/route_cost.h"

namespace rescueplan {

AssignmentCost assignment_cost(const Instance& instance, const TravelMatrices& travel, const Assignment& a) {
  AssignmentCost cost;
  auto fail = [&cost](std::string why) {
    if (cost.feasible) cost.reason = std::move(why);
    cost.feasible = false;
  };
  if (a.routes.size() != instance.vehicles().size())
    fail(fmt::format("{} routes for {} vehicles", a.routes.size(), instance.vehicles().size()));
  std::vector<int> served(instance.num_tasks(), 0);
  for (std::size_t v = 0; v < a.routes.size() && v < instance.vehicles().size(); ++v) {
    const auto& route = a.routes[v];
    const Vehicle& vehicle = instance.vehicles()[v];
    const VehicleType& type = instance.vehicle_types()[vehicle.type];
    const DistanceMatrix& m = travel.of(type.kind);
    for (std::size_t t : route) {
      if (t >= instance.num_tasks()) {
        fail(fmt::format("{}: task index {} out of range", vehicle.name, t));
        continue;
      }
      ++served[t];
    }
    if (!cost.feasible) continue;
    const double length = route_length(m, route);
    const double load = route_load(instance, route);
    if (load > type.payload_kg) fail(fmt::format("{}: load {:g} kg exceeds payload {:g} kg", vehicle.name, load, type.payload_kg));
    if (!(length <= type.range_m)) fail(fmt::format("{}: route {:.1f} m exceeds range {:g} m", vehicle.name, length, type.range_m));
    cost.total_distance_m += length;
    cost.makespan_s = std::max(cost.makespan_s, route_duration(instance, type, m, route));
  }
  for (std::size_t t = 0; t < served.size(); ++t)
    if (served[t] != 1) fail(fmt::format("task {} served {} times", instance.tasks()[t].id, served[t]));
  return cost;
}

}  // namespace rescueplan
