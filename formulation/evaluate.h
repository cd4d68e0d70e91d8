#pragma once
// Recomputes a plan's numbers from the scenario and the paths, trusting nothing the plan claims.

#include <optional>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan {

struct RouteMetrics {
  double distance_m = 0.0;  // all sorties
  double duration_s = 0.0;  // all sorties and the turnarounds between them
  double load_kg = 0.0;     // the largest load of any sortie
  double energy_j = 0.0;
  std::vector<double> sortie_distance_m;  // per sortie (of sorties_of(route), or one when they are invalid)
  std::vector<double> sortie_load_kg;
  // Per task of route.tasks, when the vehicle reaches it (docs/formats.md, "Timing"). Empty when some stop
  // is not on the path (the validator reports task-not-on-path or sortie-not-closed), since no time is then
  // defined; the latency figures below are then 0.
  std::vector<double> arrivals_s;
  double weighted_latency_s = 0.0;
  int late_tasks = 0;
  // Per sortie, when it leaves the base and when it is back (before the turnaround); empty like arrivals_s.
  std::vector<double> sortie_start_s;
  std::vector<double> sortie_end_s;
  bool stops_located = true;  // every task and every base return between sorties found along the path
};

// How far from a path a stop (task or base) may lie and still count as reached, in metres: the validator's
// default position tolerance.
inline constexpr double stop_tolerance_m = 1e-3;

// Whether the route's `sorties` are absent or concatenate to its `tasks`, each non-empty.
bool sorties_consistent(const Route& route);

struct Evaluation {
  std::vector<RouteMetrics> routes;  // one per plan route, in order
  PlanSummary summary;
};

// The length a route travels. With geometric instances it is the length of the path polyline; with fixed
// distances (benchmark files) it is the sum of the instance's matrix along base -> tasks -> base, since
// rounded, GEO and explicit distances are not lengths of any polyline.
double route_distance(const Instance& instance, const Route& route);

// Duration: distance / speed plus service times and turnarounds, or the last of `times` where a speed
// profile exists. Arrivals likewise (the timing rule of docs/formats.md).
// Throws std::invalid_argument on a vehicle or task the instance does not know (the validator reports those
// as violations instead of evaluating).
RouteMetrics evaluate_route(const Instance& instance, const Route& route);
Evaluation evaluate(const Instance& instance, const Plan& plan);

// Whether every sortie's load and distance are within its vehicle's payload and range, by within_limit
// (formulation/tolerance.h): the same decision the search and the validator make.
struct LimitCheck {
  bool payload = true;
  bool range = true;
};
LimitCheck check_limits(const VehicleType& type, const RouteMetrics& metrics);

// Where each stop of the route lies along its path, as arc length from its start: its tasks in order, with
// the base (npos in `tasks`) between two sorties. Nothing when some stop is not on the path or the instance
// has fixed distances (no path then measures the route).
struct StopArcs {
  std::vector<std::size_t> tasks;  // 0-based task index per stop; static_cast<std::size_t>(-1): the base
  std::vector<double> arc_m;
};
std::optional<StopArcs> stop_arcs(const Instance& instance, const Route& route);

// The plan with every route's distance, duration and load and the summary replaced by recomputed values.
Plan with_recomputed_metrics(const Instance& instance, Plan plan);

}  // namespace rescueplan
