#include "app/smoothing_step.h"

#include <fmt/format.h>

#include "formulation/evaluate.h"
#include "validation/route_safety.h"

namespace rescueplan::app {
void SmoothingChoice::add_to(CLI::App& command) {
  command.add_option("--smooth-spacing", options.smoothing.spacing_m, "smoothing: waypoint spacing, m")->capture_default_str();
  command.add_option("--accel", options.longitudinal_accel_mps2, "speed profile: longitudinal acceleration limit, m/s^2")
      ->check(CLI::PositiveNumber)->capture_default_str();
  command.add_option("--lateral-accel", options.lateral_accel_mps2, "speed profile: lateral acceleration limit, m/s^2")
      ->check(CLI::PositiveNumber)->capture_default_str();
  command.add_option("--air-turn-radius", options.air_min_turn_radius_m, "smoothing: turning radius limit for air vehicles, m")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
}

SmoothingStep smooth_safely(const Instance& instance, const Plan& plan, const smoothing::PlanSmoothingOptions& options) {
  smoothing::PlanSmoothing smoothed = smoothing::smooth_plan(instance, plan, options);
  SmoothingStep step{smoothed.plan, {}};
  for (std::size_t k = 0; k < step.plan.routes.size(); ++k) {
    Route& route = step.plan.routes[k];
    if (validation::less_safe(instance, plan.routes[k], route)) {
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

}  // namespace rescueplan::app
