#pragma once
// The independent plan validator: re-derives everything from the scenario and the plan's paths and trusts
// nothing the plan claims. Users bring plans from other tools too.

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "validation/violation_code.h"

namespace rescueplan::validation {

struct ValidationOptions {
  double position_tolerance_m = 1e-3;   // a path point "at" the base or a task
  double relative_tolerance = 1e-6;     // reported vs recomputed numbers ...
  double absolute_tolerance = 1e-3;     // ... differ by more than rel * |x| + abs
  double clearance_tolerance_m = 1e-6;  // rounding allowed below the safety distance
  double task_pass_tolerance_m = 1.0;   // how far a turning vehicle may pass from a task point
  double base_zone_m = -1.0;            // separation warnings skip vehicles nearer the base; < 0: 10 x safety
};

struct ValidationReport {
  std::vector<Violation> violations;
  std::vector<Violation> warnings;  // inter-vehicle separation: reported, not a violation
  bool valid() const { return violations.empty(); }
};

ValidationReport validate_plan(const Instance& instance, const Plan& plan, const ValidationOptions& options = {});

// The checks that concern one route alone, as validate_plan makes them for it: an unknown vehicle or task,
// the path (base, tasks in order, bounds, clearance, curvature), times, payload, range and the route's
// reported numbers. Not: tasks served twice or missing, a vehicle with two routes, the plan's summary, and
// separation. Its cost grows with this route only.
ValidationReport validate_route(const Instance& instance, const Route& route, const ValidationOptions& options = {});

// One line per violation ("range-exceeded uav-3 path: 15234.1 m > 15000 m (+234.1)").
std::string format_violation(const Violation& v);

}  // namespace rescueplan::validation
