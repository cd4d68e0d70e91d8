#pragma once
// Recomputes a plan's numbers from the scenario and the paths, trusting nothing the plan claims.

#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan {

struct RouteMetrics {
  double distance_m = 0.0;
  double duration_s = 0.0;
  double load_kg = 0.0;
  double energy_j = 0.0;
};

struct Evaluation {
  std::vector<RouteMetrics> routes;  // one per plan route, in order
  PlanSummary summary;
};

// The length a route travels. With geometric instances it is the length of the path polyline; with fixed
// distances (benchmark files) it is the sum of the instance's matrix along base -> tasks -> base, since
// rounded, GEO and explicit distances are not lengths of any polyline.
double route_distance(const Instance& instance, const Route& route);

// Duration: distance / speed plus service times, or the last of `times` where a speed profile exists.
// Throws std::invalid_argument on a vehicle or task the instance does not know (the validator reports those
// as violations instead of evaluating).
RouteMetrics evaluate_route(const Instance& instance, const Route& route);
Evaluation evaluate(const Instance& instance, const Plan& plan);

// Whether the route's load and distance are within its vehicle's payload and range, by within_limit
// (formulation/tolerance.h): the same decision the search and the validator make.
struct LimitCheck {
  bool payload = true;
  bool range = true;
};
LimitCheck check_limits(const VehicleType& type, const RouteMetrics& metrics);

// The plan with every route's distance, duration and load and the summary replaced by recomputed values.
Plan with_recomputed_metrics(const Instance& instance, Plan plan);

}  // namespace rescueplan
