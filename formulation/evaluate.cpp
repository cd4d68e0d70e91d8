#include "formulation/evaluate.h"

#include <algorithm>
#include <stdexcept>

#include "formulation/tolerance.h"

namespace rescueplan {
namespace {

std::size_t known_task(const Instance& instance, const std::string& id) {
  const auto k = instance.task_index(id);
  if (!k) throw std::invalid_argument("unknown task \"" + id + "\"");
  return *k;
}

const VehicleType& known_type(const Instance& instance, const std::string& vehicle) {
  const VehicleType* type = instance.type_of_vehicle(vehicle);
  if (!type) throw std::invalid_argument("unknown vehicle \"" + vehicle + "\"");
  return *type;
}

}  // namespace

double route_distance(const Instance& instance, const Route& route) {
  if (!instance.fixed_distances()) return geometry::length(route.path);
  const DistanceMatrix& m = instance.fixed_distances()->matrix;
  double total = 0.0;
  std::size_t at = 0;
  for (const std::string& id : route.tasks) {
    const std::size_t next = known_task(instance, id) + 1;
    total += m(at, next);
    at = next;
  }
  return route.tasks.empty() ? 0.0 : total + m(at, 0);
}

RouteMetrics evaluate_route(const Instance& instance, const Route& route) {
  const VehicleType& type = known_type(instance, route.vehicle);
  RouteMetrics m;
  double service_s = 0.0;
  for (const std::string& id : route.tasks) {
    const Task& task = instance.tasks()[known_task(instance, id)];
    m.load_kg += task.demand_kg;
    service_s += task.service_time_s;
  }
  m.distance_m = route_distance(instance, route);
  m.duration_s = route.times && !route.times->empty() ? route.times->back() : m.distance_m / type.speed_mps + service_s;
  m.energy_j = type.energy_per_meter * m.distance_m;
  return m;
}

LimitCheck check_limits(const VehicleType& type, const RouteMetrics& metrics) {
  return {within_limit(metrics.load_kg, type.payload_kg), within_limit(metrics.distance_m, type.range_m)};
}

Evaluation evaluate(const Instance& instance, const Plan& plan) {
  Evaluation e;
  for (const Route& r : plan.routes) {
    e.routes.push_back(evaluate_route(instance, r));
    const RouteMetrics& m = e.routes.back();
    e.summary.makespan_s = std::max(e.summary.makespan_s, m.duration_s);
    e.summary.total_distance_m += m.distance_m;
    e.summary.energy_j += m.energy_j;
  }
  return e;
}

Plan with_recomputed_metrics(const Instance& instance, Plan plan) {
  const Evaluation e = evaluate(instance, plan);
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    plan.routes[k].distance_m = e.routes[k].distance_m;
    plan.routes[k].duration_s = e.routes[k].duration_s;
    plan.routes[k].load_kg = e.routes[k].load_kg;
  }
  plan.summary = e.summary;
  return plan;
}

}  // namespace rescueplan
