// The executable's Ceres solve: loads rescueplan-ceres.so on first use (core/solver_module.h).
#include "core/solver_module.h"
#include "smoothing/smoothing_modules.h"

namespace rescueplan::smoothing::detail {

CeresRun solve_with_ceres(WaypointProblem& problem, std::vector<geometry::Point>& waypoints,
                          std::span<const geometry::Disc> discs, double margin, const SmoothingOptions& options) {
  return solver_module::table<CeresModule>().solve_with_ceres(problem, waypoints, discs, margin, options);
}

}  // namespace rescueplan::smoothing::detail
