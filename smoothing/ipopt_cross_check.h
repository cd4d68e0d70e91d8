#pragma once
// Cross-check of the Ceres smoother: the same waypoint problem with clearance and curvature as hard
// constraints, solved by Ipopt warm-started from the Ceres solution.

#include <string>
#include <vector>

#include "geometry/polyline.h"
#include "smoothing/smoother.h"

namespace rescueplan::smoothing {

struct CrossCheckResult {
  double ceres_objective = 0.0;   // smoothness + length + reference at the Ceres waypoints
  double ipopt_objective = 0.0;   // the same at the Ipopt waypoints
  double max_waypoint_difference_m = 0.0;
  double ipopt_max_constraint_violation_m = 0.0;
  double ceres_time_s = 0.0;
  double ipopt_time_s = 0.0;
  int ipopt_iterations = 0;
  bool ipopt_converged = false;
  std::string ipopt_status;
  geometry::Polyline ceres_waypoints, ipopt_waypoints;

  std::string BriefReport() const;
};

// Runs the Ceres continuation on input, then Ipopt (mu_init 1e-4, limited-memory Hessian) from its result,
// with the clearance pairs Ceres ended with and every curvature segment as constraints g <= 0.
// Throws std::invalid_argument on invalid options or input.
CrossCheckResult cross_check_with_ipopt(const SmoothingInput& input, const SmoothingOptions& options);

}  // namespace rescueplan::smoothing
