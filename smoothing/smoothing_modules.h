#pragma once

// The entry points of the smoother's two solver parts (core/solver_module.h): rescueplan-ceres.so (the
// penalty solve by Ceres) and rescueplan-ipopt.so (the constrained cross-check by Ipopt).

#include "smoothing/ipopt_cross_check.h"
#include "smoothing/waypoint_problem.h"

namespace rescueplan::smoothing {

inline constexpr const char* kCeresModuleName = "ceres";
inline constexpr const char* kCeresModuleNeeds = "Ceres with SuiteSparse, for smoothing";
struct CeresModule {
  decltype(&detail::solve_with_ceres) solve_with_ceres;
};

inline constexpr const char* kIpoptModuleName = "ipopt";
inline constexpr const char* kIpoptModuleNeeds = "Ipopt, for the smoothing cross-check";
struct IpoptModule {
  decltype(&smoothing::cross_check_with_ipopt) cross_check_with_ipopt;
};

}  // namespace rescueplan::smoothing
