#pragma once
// Turns a method's SolveResult into the Plan value: one route per vehicle with tasks, the path through them
// leg by leg, and every number recomputed from the path (evaluate.h).

#include "formulation/assignment.h"
#include "formulation/leg_paths.h"
#include "formulation/plan.h"

namespace rescueplan {

// A route the assignment cuts into several sorties returns to the base between them and lists them in
// Route::sorties. Idle vehicles are omitted. The status and reason come from the result; the method record from it too.
Plan build_plan(const Instance& instance, const SolveResult& result, const LegPaths& legs);

}  // namespace rescueplan
