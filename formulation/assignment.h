#pragma once
// The result every allocation method returns before paths are built: which vehicle serves which tasks in
// which order, with a status (OMPL's planner-status habit) and statistics.

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "formulation/travel_matrices.h"

namespace rescueplan {

struct Assignment {
  // One entry per vehicle of instance.vehicles(), in that order: 0-based task indices in visiting order.
  std::vector<std::vector<std::size_t>> routes;
};

struct AssignmentCost {
  double makespan_s = 0.0;
  double total_distance_m = 0.0;
  bool feasible = true;  // every task once, payload and range respected
  std::string reason;    // the first violation, when not feasible
};

// Makespan and total distance by the travel matrices, and whether payload, range and coverage hold.
AssignmentCost assignment_cost(const Instance& instance, const TravelMatrices& travel, const Assignment& a);

struct SolveResult {
  PlanStatus status = PlanStatus::feasible;
  std::string reason;  // infeasible or timeout: why
  Assignment assignment;
  AssignmentCost cost;
  double runtime_s = 0.0;
  MethodRecord method;  // every option of the method and its seed, copied into the plan
};

}  // namespace rescueplan
