#pragma once
// Cross-check of the Ceres smoother: the same waypoint problem with clearance and curvature as hard
// constraints, solved by Ipopt warm-started from the Ceres solution.

#include <string>
#include <vector>

#include "geometry/polyline.h"
#include "smoothing/smoother.h"

namespace rescueplan::smoothing {

struct CrossCheckOptions {
  bool exact_hessian = true;            // false: Ipopt's limited-memory quasi-Newton Hessian (L-BFGS)
  double tolerance = 1e-8;              // Ipopt's `tol` (scaled KKT error)
  double constraint_tolerance_m = 1e-6; // Ipopt's `constr_viol_tol`
  int max_iterations = 500;
  int print_level = 0;                  // Ipopt's own log on stdout, 0..12

  std::string invalid_reason() const;
};

struct CrossCheckResult {
  double ceres_objective = 0.0;   // smoothness + length + reference at the Ceres waypoints
  double ipopt_objective = 0.0;   // the same at the Ipopt waypoints
  double max_waypoint_difference_m = 0.0;
  double ceres_max_constraint_violation_m = 0.0;  // what the penalty left, by the same measure
  double ipopt_max_constraint_violation_m = 0.0;
  double ceres_time_s = 0.0;
  double ipopt_time_s = 0.0;
  int ipopt_iterations = 0;       // over both attempts
  int ipopt_attempts = 0;         // 1: the monotone barrier update converged; 2: the adaptive one was needed
  int constraints = 0;            // Ipopt's constraint rows
  bool ipopt_converged = false;
  std::string ipopt_status;
  geometry::Polyline ceres_waypoints, ipopt_waypoints;

  std::string BriefReport() const;
};

// Runs the Ceres continuation on input, then Ipopt from its result, with the clearance pairs Ceres ended with
// and every curvature segment as constraints g <= 0, the multipliers started at those the penalty implies,
// the exact Hessian of the Lagrangian (or L-BFGS), first with the monotone and then, if that fails, with
// the adaptive barrier update (docs/smoothing.md).
// Throws std::invalid_argument on invalid options or input.
CrossCheckResult cross_check_with_ipopt(const SmoothingInput& input, const SmoothingOptions& options,
                                        const CrossCheckOptions& check = {});

}  // namespace rescueplan::smoothing
