#include "formulation/plan_builder.h"

#include "formulation/evaluate.h"

namespace rescueplan {

Plan build_plan(const Instance& instance, const SolveResult& result, const LegPaths& legs) {
  Plan plan;
  plan.scenario = instance.name();
  plan.method = result.method;
  plan.status = result.status;
  plan.reason = result.reason;
  for (std::size_t v = 0; v < result.assignment.routes.size(); ++v) {
    const auto& tasks = result.assignment.routes[v];
    if (tasks.empty()) continue;
    const Vehicle& vehicle = instance.vehicles()[v];
    const VehicleKind kind = instance.vehicle_types()[vehicle.type].kind;
    Route route;
    route.vehicle = vehicle.name;
    route.path.push_back(instance.base());
    std::size_t at = 0;
    auto append = [&](std::size_t next) {
      const geometry::Polyline leg = legs.leg(kind, at, next);
      // Each leg starts where the previous one ended: skip its first point.
      route.path.insert(route.path.end(), leg.begin() + 1, leg.end());
      at = next;
    };
    const std::span<const std::size_t> sizes = result.assignment.sorties_of(v);
    std::size_t in_sortie = 0, sortie = 0;
    for (std::size_t t : tasks) {
      if (!sizes.empty() && sortie < sizes.size() && in_sortie == sizes[sortie]) {
        append(0);  // back to the base between two sorties
        ++sortie;
        in_sortie = 0;
      }
      route.tasks.push_back(instance.tasks()[t].id);
      if (sizes.size() > 1) {
        if (in_sortie == 0) route.sorties.emplace_back();
        route.sorties.back().push_back(route.tasks.back());
      }
      append(t + 1);
      ++in_sortie;
    }
    append(0);
    plan.routes.push_back(std::move(route));
  }
  return with_recomputed_metrics(instance, std::move(plan));
}

}  // namespace rescueplan
