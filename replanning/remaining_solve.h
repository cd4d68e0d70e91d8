#pragma once
// Solving the remaining problem of a replan to a plan that keeps every payload, range and sortie limit. A
// method can return an infeasible plan (the memetic returns its best infeasible one when it finds no
// feasible one, trading a payload or a range against a deadline): a plan that puts a 15 kg load on a 5 kg
// drone is no plan at all. So when the solved plan is invalid, the remaining problem is relaxed and solved
// again, until the plan validates:
//   1. deadlines first: a task late in the plan, or in a sortie over its vehicle's limits, keeps no
//      deadline (all tasks keep none when those hold no deadline): it is served as early as the rest
//      allows, possibly late, which the replanned plan's validation then reports;
//   2. then, once no deadline is left, one task at a time is left out (it fails, named with the reason): of
//      the tasks in a sortie over its limits (those its vehicle cannot carry at all first, else all of
//      them), or missing from the plan, the one of lowest priority, then the heaviest (payload) or the
//      farthest (range), then by id.
// A feasible plan that serves fewer tasks is preferred to an infeasible one that serves them all.

#include <string>
#include <vector>

#include "formulation/geometry_profiles.h"
#include "formulation/instance.h"
#include "formulation/plan.h"
#include "pipeline/methods.h"
#include "pipeline/solve_options.h"

namespace rescueplan::replanning {

struct RemainingPlan {
  Plan plan;                          // names the vehicles and tasks of the instance solved last
  bool valid = false;                 // the validator found no violation (false only when nothing helped)
  std::vector<std::string> relaxed;   // tasks whose deadline was lifted, in order
  std::vector<std::string> failed;    // tasks left out, in order
  std::vector<std::string> warnings;  // one per task relaxed or left out, for a person
  int solves = 0;
};

// `remaining` is the remaining problem (one vehicle type per vehicle, named like the vehicle). The solves
// share one time limit, options.time_limit_s counted from `started` (one deadline, pipeline/stage_budget.h):
// a solve again gets only what the solves before it left, and once the deadline has passed each method
// stops at its first check. `same_map`: the profiles of the map the remaining problem is on (its obstacles),
// whose visibility graphs every solve reuses (pipeline::solve). Throws like pipeline::solve.
RemainingPlan solve_remaining(const Instance& remaining, const pipeline::SolveOptions& options,
                              pipeline::Clock::time_point started = pipeline::Clock::now(),
                              const GeometryProfiles* same_map = nullptr);

}  // namespace rescueplan::replanning
