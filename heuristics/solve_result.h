#pragma once
// Turning a heuristic's routes into the SolveResult contract, and reporting it (Ceres' BriefReport habit).

#include <string>

#include "formulation/assignment.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics {

// Cuts each route into sorties (with_best_sortie_cuts, for `objective`) and costs the routes with
// assignment_cost(); status feasible, or infeasible with the first violation as reason (prefixed by
// `context` when given, for example why a method could not respect a constraint).
SolveResult make_solve_result(const Instance& instance, const TravelMatrices& travel, Routes routes,
                              MethodRecord method, double runtime_s, const std::string& context = "",
                              Objective objective = Objective::makespan);

// One line: status, total distance, makespan, runtime, and the reason when not feasible.
std::string brief_report(const SolveResult& result);

}  // namespace rescueplan::heuristics
