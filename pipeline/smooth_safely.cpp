#include "pipeline/smooth_safely.h"

#include <fmt/format.h>
#include <utility>

#include "formulation/evaluate.h"
#include "validation/route_safety.h"

namespace rescueplan::pipeline {

SmoothingStep smooth_safely(const Instance& instance, const Plan& plan, const smoothing::PlanSmoothingOptions& options) {
  smoothing::PlanSmoothing smoothed = smoothing::smooth_plan(instance, plan, options);
  SmoothingStep step{std::move(smoothed.plan), {}, {}};
  if (smoothed.stopped_routes > 0) step.warnings.push_back(smoothing::stopped_by_deadline_warning(smoothed.stopped_routes));
  for (std::size_t k = 0; k < step.plan.routes.size(); ++k) {
    Route& route = step.plan.routes[k];
    if (validation::less_safe(instance, plan.routes[k], route)) {
      route = plan.routes[k];
      route.notes.push_back("smoothing kept out: the smoothed path was less safe than this one");
      step.report.push_back(fmt::format("{}: kept unsmoothed (smoothed path less safe)", route.vehicle));
    }
  }
  for (const smoothing::RouteSmoothingReport& r : smoothed.routes)
    step.report.push_back(fmt::format("{}: {}", r.vehicle, r.brief));
  step.plan = with_recomputed_metrics(instance, std::move(step.plan));
  return step;
}

}  // namespace rescueplan::pipeline
