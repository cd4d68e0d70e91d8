#include "heuristics/fitness.h"

#include <algorithm>
#include <cmath>

#include "formulation/route_cost.h"
#include "formulation/tolerance.h"
#include "heuristics/route_score.h"

namespace rescueplan::heuristics {

std::string Penalties::invalid_reason() const {
  if (!(per_violation >= 0.0) || !(per_kg >= 0.0) || !(per_m >= 0.0)) return "penalty weights must be >= 0";
  if (!std::isfinite(per_violation) || !std::isfinite(per_kg) || !std::isfinite(per_m))
    return "penalty weights must be finite";
  return "";
}

void Penalties::record(MethodRecord& method, const std::string& prefix) const {
  set_method(method, prefix + "penalty_per_violation", per_violation);
  set_method(method, prefix + "penalty_per_kg", per_kg);
  set_method(method, prefix + "penalty_per_m", per_m);
}

namespace {

// The mission rule (heuristics/route_score.h): every route cut into sorties and timed; the routes' values
// combined as the objective combines them, and their penalties added.
struct MissionValue {
  double objective = 0.0;
  double penalty = 0.0;
};

MissionValue mission_value(const Instance& instance, const TravelMatrices& travel, const Routes& routes,
                           Objective objective, const Penalties& penalties) {
  MissionValue out;
  for (std::size_t v = 0; v < routes.size(); ++v) {
    const RouteScore score =
        score_route(instance, type_of(instance, v), matrix_of(instance, travel, v), routes[v], objective, penalties);
    const double value = route_objective(score.schedule, objective);
    out.objective = objective == Objective::makespan ? std::max(out.objective, value) : out.objective + value;
    out.penalty += score.penalty;
  }
  return out;
}

}  // namespace

double objective_value(const Instance& instance, const TravelMatrices& travel, const Routes& routes, Objective objective) {
  if (needs_mission_timing(instance, objective)) return mission_value(instance, travel, routes, objective, {}).objective;
  double total = 0.0;
  double makespan = 0.0;
  for (std::size_t v = 0; v < routes.size(); ++v) {
    const DistanceMatrix& m = matrix_of(instance, travel, v);
    if (objective == Objective::distance) {
      total += route_length(m, routes[v]);
    } else {
      makespan = std::max(makespan, route_duration(instance, type_of(instance, v), m, routes[v]));
    }
  }
  return objective == Objective::distance ? total : makespan;
}

double penalised_fitness(const Instance& instance, const TravelMatrices& travel, const Routes& routes,
                         Objective objective, const Penalties& penalties) {
  if (needs_mission_timing(instance, objective)) {
    const MissionValue m = mission_value(instance, travel, routes, objective, penalties);
    return m.objective + m.penalty;
  }
  double penalty = 0.0;
  for (std::size_t v = 0; v < routes.size(); ++v) {
    const VehicleType& type = type_of(instance, v);
    const double load = route_load(instance, routes[v]);
    if (!within_limit(load, type.payload_kg)) penalty += penalties.per_violation + penalties.per_kg * (load - type.payload_kg);
    const double length = route_length(matrix_of(instance, travel, v), routes[v]);
    if (!within_limit(length, type.range_m)) {
      penalty += penalties.per_violation;
      if (penalties.per_m > 0.0) penalty += penalties.per_m * (length - type.range_m);  // +inf when unreachable
    }
  }
  return objective_value(instance, travel, routes, objective) + penalty;
}

}  // namespace rescueplan::heuristics
