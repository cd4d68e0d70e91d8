#pragma once
// Exact allocation and sequencing by dynamic programming over task subsets (docs/exact.md): the proven
// optimum for objective makespan (ties: least total distance), distance (ties: least makespan) or latency
// (ties: least makespan), with the mission model's sorties, turnarounds and deadlines (vehicle_plans.h).

#include <cstddef>
#include <string>

#include "formulation/assignment.h"
#include "formulation/objective.h"
#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

struct ExactDpOptions {
  Objective objective = Objective::makespan;
  // Refuse instances with more tasks: the work grows as (routes per type) x 3^n. 16 runs in seconds. The
  // mission model (sorties, deadlines or latency) takes at most vehicle_plans_max_tasks (16).
  std::size_t max_tasks = 16;

  // Empty when valid, else what is wrong.
  std::string invalid_reason() const;
};

// Status `optimal` with a proven-optimal assignment, or `infeasible` with the reason (a task no vehicle can
// serve, or a fleet too small for every partition). Routes are cut into sorties (Assignment::sortie_sizes)
// for types that may fly more than one. Throws std::invalid_argument for invalid options or
// more than options.max_tasks tasks. The cost is assignment_cost() of the returned assignment.
SolveResult solve_exact_dp(const Instance& instance, const TravelMatrices& travel, const ExactDpOptions& options);

}  // namespace rescueplan::exact
