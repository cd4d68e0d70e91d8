// What the Ipopt cross-check accepts and how it reports, apart from the check itself (ipopt_cross_check.cpp):
// neither needs Ipopt loaded (core/solver_module.h).
#include <sstream>
#include <string>

#include "smoothing/ipopt_cross_check.h"

namespace rescueplan::smoothing {

std::string CrossCheckOptions::invalid_reason() const {
  if (!(tolerance > 0.0)) return "tolerance must be positive";
  if (!(constraint_tolerance_m > 0.0)) return "constraint_tolerance_m must be positive";
  if (max_iterations < 1) return "max_iterations must be at least 1";
  if (print_level < 0 || print_level > 12) return "print_level must be in 0..12";
  return {};
}

std::string CrossCheckResult::BriefReport() const {
  std::ostringstream out;
  out << "Cross-check: Ceres " << ceres_objective << " in " << ceres_time_s << " s (violation "
      << ceres_max_constraint_violation_m << " m), Ipopt " << ipopt_objective << " in " << ipopt_time_s << " s ("
      << ipopt_status << ", " << ipopt_iterations << " iterations in " << ipopt_attempts << " attempt(s), " << constraints << " constraints, violation "
      << ipopt_max_constraint_violation_m << " m), largest waypoint difference " << max_waypoint_difference_m << " m";
  return out.str();
}

}  // namespace rescueplan::smoothing
