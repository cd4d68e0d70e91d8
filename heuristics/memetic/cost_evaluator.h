#pragma once
// The search cost of the memetic solver, apart from the data (SearchData) and the random state:
//   cost = primary + tie_weight * secondary + load_weight * (kg over payload) + range_weight * (m over range)
// summed over routes for the penalties, where (primary, secondary) is (makespan_s, total_distance_m) for the
// makespan objective, (total_distance_m, makespan_s) for total_distance and (weighted latency, makespan_s)
// for latency (the cumulative cost of Ngueveu, Prins and Wolfler Calvo's memetic algorithm for the
// cumulative CVRP, weighted by priority). Under the mission model "m over range" also counts lateness and
// sorties beyond the count (mission_route.h). The weights are adapted by the solver; a feasible solution's
// cost does not depend on them.

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/tolerance.h"
#include "heuristics/fitness.h"
#include "heuristics/memetic/search_data.h"

namespace rescueplan::heuristics::memetic {

// What the cost needs of one route.
struct RouteStats {
  double length_m = 0.0;
  double load_kg = 0.0;
  double service_s = 0.0;
};

class CostEvaluator {
 public:
  CostEvaluator(Objective objective, double tie_weight, double load_weight, double range_weight)
      : objective_(objective), tie_weight_(tie_weight), load_weight_(load_weight), range_weight_(range_weight) {}

  Objective objective() const { return objective_; }
  double tie_weight() const { return tie_weight_; }
  double load_weight() const { return load_weight_; }
  double range_weight() const { return range_weight_; }
  void set_weights(double load_weight, double range_weight) {
    load_weight_ = load_weight;
    range_weight_ = range_weight;
  }

  static double duration(const RouteStats& s, const VehicleProfile& p) { return s.length_m / p.speed_mps + s.service_s; }
  // Within the limit by the shared tolerance (formulation/tolerance.h) is no excess, as for the evaluator
  // and the validator.
  static double load_excess(const RouteStats& s, const VehicleProfile& p) {
    return within_limit(s.load_kg, p.payload_kg) ? 0.0 : s.load_kg - p.payload_kg;
  }
  static double range_excess(const RouteStats& s, const VehicleProfile& p) {
    return within_limit(s.length_m, p.range_m) ? 0.0 : s.length_m - p.range_m;  // +infinity for an unreachable leg
  }

  double penalty(double load_excess_kg, double range_excess_m) const {
    return (load_excess_kg > 0.0 ? load_weight_ * load_excess_kg : 0.0) +
           (range_excess_m > 0.0 ? range_weight_ * range_excess_m : 0.0);
  }
  double route_penalty(const RouteStats& s, const VehicleProfile& p) const {
    return penalty(load_excess(s, p), range_excess(s, p));
  }

  // primary + tie_weight * secondary + penalty.
  double cost(double makespan_s, double distance_m, double penalty, double latency_s = 0.0) const {
    if (objective_ == Objective::latency) return latency_s + tie_weight_ * makespan_s + penalty;
    return objective_ == Objective::makespan ? makespan_s + tie_weight_ * distance_m + penalty
                                             : distance_m + tie_weight_ * makespan_s + penalty;
  }
  // The same for changes of the three terms (avoids cancellation between large totals).
  double cost_change(double makespan_change, double distance_change, double penalty_change) const {
    return cost(makespan_change, distance_change, penalty_change);
  }

 private:
  Objective objective_;
  double tie_weight_;
  double load_weight_;
  double range_weight_;
};

}  // namespace rescueplan::heuristics::memetic
