#pragma once
// The genetic algorithms' fitness: the objective plus penalties for payload and range violations (lower is
// better); with sorties, deadlines or the latency objective, each route's best cut into sorties and
// penalties for sorties, deadlines and per-sortie limits (heuristics/route_score.h). With the default weights any infeasible assignment scores worse than any feasible one of a
// realistic size (objective below 1e7 m or s).

#include <string>

#include "formulation/objective.h"
#include "formulation/plan.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics {

// In fitness units (metres for total_distance, seconds for makespan) per unit of violation.
struct Penalties {
  double per_violation = 1e7;  // for each route over payload, and each over range
  double per_kg = 1e4;         // per kilogram over payload
  double per_m = 10.0;         // per metre over range (an unreachable leg: +infinity)

  std::string invalid_reason() const;
  void record(MethodRecord& method, const std::string& prefix) const;
};

double objective_value(const Instance& instance, const TravelMatrices& travel, const Routes& routes, Objective objective);

// objective_value + per_violation * (#violations) + per_kg * (kg over) + per_m * (m over).
double penalised_fitness(const Instance& instance, const TravelMatrices& travel, const Routes& routes,
                         Objective objective, const Penalties& penalties);

}  // namespace rescueplan::heuristics
