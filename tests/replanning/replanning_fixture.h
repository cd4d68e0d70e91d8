#pragma once
// The fixtures of the replanning tests: the 15-task mission scenario and a plan for it, made once per test
// binary (deterministic: the memetic stopped by an iteration count).

#include "formulation/plan.h"
#include "pipeline/solve.h"
#include "replanning_inputs.h"

namespace rescueplan::replanning::testing {

inline pipeline::SolveOptions quick_options(Objective objective = Objective::latency) {
  pipeline::SolveOptions o;
  o.allocation = pipeline::Allocation::memetic;
  o.objective = objective;
  o.smoothing = pipeline::Smoothing::none;
  o.memetic.max_iterations = 300;
  o.memetic.max_iterations_no_improvement = 200;
  return o;
}

// The plan at 0 for mission-15: geodesic paths without times (the evaluator's cruise timing).
inline const Plan& mission15_plan() {
  static const Plan plan = pipeline::solve(mission15(), quick_options()).plan;
  return plan;
}

// The same, smoothed by Ceres: routes with `times` from a speed profile.
inline const Plan& mission15_smoothed_plan() {
  static const Plan plan = [] {
    pipeline::SolveOptions o = quick_options();
    o.smoothing = pipeline::Smoothing::ceres;
    return pipeline::solve(mission15(), o).plan;
  }();
  return plan;
}

}  // namespace rescueplan::replanning::testing
