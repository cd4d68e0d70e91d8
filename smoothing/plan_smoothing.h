#pragma once
// Smoothing a whole plan: every route through smooth_path with its vehicle's kind, turning radius, range,
// blocking discs and speed, the base and the tasks held fixed; a speed profile gives per-point times. Routes
// are independent problems, smoothed in parallel (TBB) and put back in plan order.

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "smoothing/smoother.h"

namespace rescueplan::smoothing {

struct PlanSmoothingOptions {
  SmoothingOptions smoothing;
  double air_min_turn_radius_m = 0.0;      // the configurable limit for air vehicles; 0: none
  double longitudinal_accel_mps2 = 2.0;    // speed profile limits, every vehicle
  double lateral_accel_mps2 = 2.0;
  // smoothing.deadline, when set, ends the stage: a route not smoothed by then keeps its input path (valid
  // as it was) with a note saying so, and is counted in PlanSmoothing::stopped_routes.
  // Routes smoothed at once, each on its own (Ceres single-threaded per route, so the result does not
  // depend on this); 0: one per hardware thread.
  int threads = 0;
  std::string invalid_reason() const;
};

// What smoothing one route did (SmoothingResult::BriefReport); the smoothed path itself is in the plan, not
// kept twice (at 1,000 tasks the paths are most of the memory).
struct RouteSmoothingReport {
  std::string vehicle;
  std::string brief;
};

struct PlanSmoothing {
  Plan plan;  // metrics recomputed (durations from the speed profile), method "smoothing": "ceres"
  std::vector<RouteSmoothingReport> routes;
  std::size_t stopped_routes = 0;  // routes left unsmoothed by smoothing.deadline
};

// The note on a route the deadline left unsmoothed, and the plan-level warning naming how many there are.
inline constexpr const char* kStoppedByDeadlineNote = "smoothing stopped by the time limit: the unsmoothed path is kept";
std::string stopped_by_deadline_warning(std::size_t routes);

// The inputs smooth_path gets for one route: fixed indices at the base and at the vertex of each task in
// order (a task lying inside a segment gets a vertex inserted). Throws std::invalid_argument naming the
// route when a task is not on its path or the vehicle is unknown (validate the plan first).
SmoothingInput smoothing_input(const Instance& instance, const Route& route, const PlanSmoothingOptions& options);

PlanSmoothing smooth_plan(const Instance& instance, const Plan& plan, const PlanSmoothingOptions& options);

}  // namespace rescueplan::smoothing
