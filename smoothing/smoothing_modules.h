#pragma once

// The entry points of the smoother's two solver parts (core/solver_module.h): rescueplan-ceres.so (the
// penalty solve by Ceres) and rescueplan-ipopt.so (the constrained cross-check by Ipopt).

#include "smoothing/ipopt_cross_check.h"
#include "smoothing/waypoint_problem.h"

namespace rescueplan::smoothing {

struct CeresModule {
  static constexpr const char* name = "ceres";
  static constexpr const char* needs = "Ceres with SuiteSparse, for smoothing";
  decltype(&detail::solve_with_ceres) solve_with_ceres;
};

struct IpoptModule {
  static constexpr const char* name = "ipopt";
  static constexpr const char* needs = "Ipopt, for the smoothing cross-check";
  decltype(&smoothing::cross_check_with_ipopt) cross_check_with_ipopt;
};

}  // namespace rescueplan::smoothing
