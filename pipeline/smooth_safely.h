#pragma once
// The smoothing stage of `solve` and `smooth`: smooth every route, then keep a smoothed route only where the
// independent validator finds it no less safe than the route it replaces. Under options.smoothing.deadline
// the routes not smoothed by then keep their paths, and a warning says how many.

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "smoothing/plan_smoothing.h"

namespace rescueplan::pipeline {

struct SmoothingStep {
  Plan plan;
  std::vector<std::string> report;  // one line per route, for a person
  std::vector<std::string> warnings;  // what the reader must know: routes the time limit left unsmoothed
};

SmoothingStep smooth_safely(const Instance& instance, const Plan& plan, const smoothing::PlanSmoothingOptions& options);

}  // namespace rescueplan::pipeline
