#pragma once
// The smoothing stage of `solve` and `smooth`: smooth every route, then keep a smoothed route only where the
// independent validator finds it no less safe than the route it replaces.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "smoothing/plan_smoothing.h"

namespace rescueplan::app {

struct SmoothingChoice {
  smoothing::PlanSmoothingOptions options;
  void add_to(CLI::App& command);
};

struct SmoothingStep {
  Plan plan;
  std::vector<std::string> report;  // one line per route, for a person
};

SmoothingStep smooth_safely(const Instance& instance, const Plan& plan, const smoothing::PlanSmoothingOptions& options);

}  // namespace rescueplan::app
