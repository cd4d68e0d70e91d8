#include "pipeline/smooth_safely.h"

#include <fmt/format.h>
#include <set>

#include "formulation/evaluate.h"
#include "validation/validate.h"

namespace rescueplan::pipeline {
namespace {

// The violations of one route that concern safety or feasibility of the path itself.
std::multiset<std::string> path_violations(const Instance& instance, const Plan& plan, const std::string& vehicle) {
  static const std::set<std::string> kinds{"clearance", "range-exceeded", "out-of-bounds", "task-not-on-path",
                                           "path-not-at-base", "curvature", "times-invalid"};
  std::multiset<std::string> codes;
  for (const Violation& v : validation::validate_plan(instance, plan).violations)
    if (v.vehicle == vehicle && kinds.count(v.code)) codes.insert(v.code);
  return codes;
}

// Safety codes the smoothed route has more of than the unsmoothed one.
bool less_safe(const std::multiset<std::string>& before, const std::multiset<std::string>& after) {
  for (const std::string& code : after)
    if (after.count(code) > before.count(code)) return true;
  return false;
}

}  // namespace

SmoothingStep smooth_safely(const Instance& instance, const Plan& plan, const smoothing::PlanSmoothingOptions& options) {
  smoothing::PlanSmoothing smoothed = smoothing::smooth_plan(instance, plan, options);
  SmoothingStep step{smoothed.plan, {}};
  for (std::size_t k = 0; k < step.plan.routes.size(); ++k) {
    Route& route = step.plan.routes[k];
    const auto before = path_violations(instance, plan, route.vehicle);
    const auto after = path_violations(instance, step.plan, route.vehicle);
    if (less_safe(before, after)) {
      route = plan.routes[k];
      route.notes.push_back("smoothing kept out: the smoothed path was less safe than this one");
      step.report.push_back(fmt::format("{}: kept unsmoothed (smoothed path less safe)", route.vehicle));
    }
  }
  for (const smoothing::RouteSmoothingReport& r : smoothed.routes)
    step.report.push_back(fmt::format("{}: {}", r.vehicle, r.result.BriefReport()));
  step.plan = with_recomputed_metrics(instance, std::move(step.plan));
  return step;
}

}  // namespace rescueplan::pipeline
