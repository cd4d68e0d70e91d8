#pragma once
// The result every allocation method returns before paths are built: which vehicle serves which tasks in
// which order, with a status (OMPL's planner-status habit) and statistics.

#include <span>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/plan.h"
#include "formulation/travel_matrices.h"

namespace rescueplan {

struct Assignment {
  // One entry per vehicle of instance.vehicles(), in that order: 0-based task indices in visiting order.
  std::vector<std::vector<std::size_t>> routes;
  // Per vehicle, how its route is cut into sorties (tasks per sortie, summing to the route's size). Empty,
  // or empty for a vehicle: one sortie. Methods that only order tasks leave it empty and the pipeline cuts
  // their routes by best_sortie_cut (formulation/sortie_schedule.h).
  std::vector<std::vector<std::size_t>> sortie_sizes;

  std::span<const std::size_t> sorties_of(std::size_t vehicle) const {
    return vehicle < sortie_sizes.size() ? std::span<const std::size_t>(sortie_sizes[vehicle]) : std::span<const std::size_t>();
  }
};

struct AssignmentCost {
  double makespan_s = 0.0;
  double total_distance_m = 0.0;
  double weighted_latency_s = 0.0;  // sum of priority x arrival
  int late_tasks = 0;
  bool feasible = true;  // every task once; payload, range, sorties and deadlines respected
  std::string reason;    // the first violation, when not feasible
};

// Makespan, total distance and weighted latency by the travel matrices (the timing rule of
// formulation/sortie_schedule.h), and whether coverage, payload and range per sortie, the sortie count and
// the deadlines hold.
AssignmentCost assignment_cost(const Instance& instance, const TravelMatrices& travel, const Assignment& a);

// The value of `objective` for that cost.
double objective_value(const AssignmentCost& cost, Objective objective);

// Every route of `a` cut into sorties by best_sortie_cut for `objective`, where the method left it uncut and
// the vehicle may fly more than one sortie. A route no cut makes feasible keeps one sortie, so that
// assignment_cost reports why.
Assignment with_best_sortie_cuts(const Instance& instance, const TravelMatrices& travel, Assignment a,
                                 Objective objective);

struct SolveResult {
  PlanStatus status = PlanStatus::feasible;
  std::string reason;  // infeasible or timeout: why
  Assignment assignment;
  AssignmentCost cost;
  double runtime_s = 0.0;
  MethodRecord method;  // every option of the method and its seed, copied into the plan
};

}  // namespace rescueplan
