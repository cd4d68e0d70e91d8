#include "formulation/assignment.h"

#include <algorithm>
#include <fmt/format.h>

#include "formulation/sortie_schedule.h"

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
    const std::span<const std::size_t> sizes = a.sorties_of(v);
    std::size_t cut_total = 0;
    for (std::size_t s : sizes) cut_total += s;
    if (!sizes.empty() && (cut_total != route.size() || std::count(sizes.begin(), sizes.end(), 0u) > 0)) {
      fail(fmt::format("{}: sorties of {} tasks in all for a route of {}", vehicle.name, cut_total, route.size()));
      continue;
    }
    const SortieSchedule s = schedule_sorties(instance, type, m, route, sizes);
    if (const auto why = schedule_violation(instance, type, s)) fail(fmt::format("{}: {}", vehicle.name, *why));
    cost.total_distance_m += s.distance_m;
    cost.makespan_s = std::max(cost.makespan_s, s.duration_s);
    cost.weighted_latency_s += s.weighted_latency_s;
    cost.late_tasks += s.late_tasks;
  }
  for (std::size_t t = 0; t < served.size(); ++t)
    if (served[t] != 1) fail(fmt::format("task {} served {} times", instance.tasks()[t].id, served[t]));
  return cost;
}

double objective_value(const AssignmentCost& cost, Objective objective) {
  switch (objective) {
    case Objective::makespan: return cost.makespan_s;
    case Objective::distance: return cost.total_distance_m;
    case Objective::latency: return cost.weighted_latency_s;
  }
  return cost.makespan_s;
}

Assignment with_best_sortie_cuts(const Instance& instance, const TravelMatrices& travel, Assignment a,
                                 Objective objective) {
  a.sortie_sizes.resize(a.routes.size());
  for (std::size_t v = 0; v < a.routes.size() && v < instance.vehicles().size(); ++v) {
    const VehicleType& type = instance.vehicle_types()[instance.vehicles()[v].type];
    if (!a.sortie_sizes[v].empty() || type.sorties == 1 || a.routes[v].empty()) continue;
    if (const auto cut = best_sortie_cut(instance, type, travel.of(type.kind), a.routes[v], objective))
      a.sortie_sizes[v] = cut->sortie_sizes;
  }
  return a;
}

}  // namespace rescueplan
