// The smoother's Ceres solve (waypoint_problem.h): the only code that runs Ceres, the solver part
// rescueplan-ceres.so (core/solver_module.h).
#include <chrono>
#include <vector>

#include <ceres/ceres.h>

#include "smoothing/cost_terms.h"
#include "smoothing/waypoint_problem.h"

namespace rescueplan::smoothing::detail {

using geometry::Point;

CeresRun solve_with_ceres(WaypointProblem& problem, std::vector<Point>& w, std::span<const geometry::Disc> discs,
                          double margin, const SmoothingOptions& options) {
  CeresRun run;
  run.clearance_weight = options.initial_penalty_weight;
  run.curvature_weight = options.initial_penalty_weight;
  const std::size_t n = w.size();
  // Point is two contiguous doubles, but copy to plain arrays rather than rely on its layout.
  std::vector<double> xy(2 * n);
  for (int round = 0; round < options.max_continuation_rounds; ++round) {
    double seconds_left = 0.0;
    if (options.deadline) {
      seconds_left = std::chrono::duration<double>(*options.deadline - std::chrono::steady_clock::now()).count();
      if (seconds_left <= 0.0) {
        run.stopped_by_deadline = true;
        break;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      xy[2 * i] = w[i].x;
      xy[2 * i + 1] = w[i].y;
    }
    select_clearance_terms(problem, w, discs, margin, options.obstacle_search_m);
    ceres::Problem::Options problem_options;
    ceres::Problem cp(problem_options);
    auto block = [&](std::size_t i) { return &xy[2 * i]; };
    auto all_fixed = [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i <= hi; ++i)
        if (!problem.fixed[i]) return false;
      return true;
    };
    for (std::size_t i = 0; i < n; ++i) cp.AddParameterBlock(block(i), 2);
    for (std::size_t i = 1; i + 1 < n; ++i)
      if (!all_fixed(i - 1, i + 1))
        cp.AddResidualBlock(terms::SecondDifference::Create(problem.smoothness_weight), nullptr, block(i - 1), block(i), block(i + 1));
    for (std::size_t i = 1; i < n; ++i)
      if (!all_fixed(i - 1, i)) cp.AddResidualBlock(terms::SegmentVector::Create(problem.length_weight), nullptr, block(i - 1), block(i));
    for (std::size_t i = 0; i < n; ++i)
      if (!problem.fixed[i]) cp.AddResidualBlock(terms::ReferencePull::Create(problem.reference[i], problem.reference_weight), nullptr, block(i));
    for (const ClearanceTerm& t : problem.point_terms)
      cp.AddResidualBlock(terms::PointClearance::Create(t.center, t.target, run.clearance_weight, true), nullptr, block(t.index));
    for (const ClearanceTerm& t : problem.midpoint_terms)
      cp.AddResidualBlock(terms::MidpointClearance::Create(t.center, t.target, run.clearance_weight, true), nullptr,
                          block(t.index), block(t.index + 1));
    if (problem.curvature_radius > 0.0 && n >= 3) {
      const double r = problem.curvature_radius, wc = run.curvature_weight;
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const bool head = i == 0, tail = i + 2 == n;
        if (head && tail) continue;
        if (head) {
          if (!all_fixed(0, 2)) cp.AddResidualBlock(terms::EndSegmentCurvature::Create(r, wc, true), nullptr, block(2), block(1), block(0));
        } else if (tail) {
          if (!all_fixed(i - 1, i + 1))
            cp.AddResidualBlock(terms::EndSegmentCurvature::Create(r, wc, true), nullptr, block(i - 1), block(i), block(i + 1));
        } else if (!all_fixed(i - 1, i + 2)) {
          cp.AddResidualBlock(terms::SegmentCurvature::Create(r, wc, true), nullptr, block(i - 1), block(i), block(i + 1), block(i + 2));
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i)
      if (problem.fixed[i]) cp.SetParameterBlockConstant(block(i));

    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    so.max_num_iterations = options.max_iterations_per_round;
    so.num_threads = 1;  // deterministic
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    so.function_tolerance = 1e-14;
    so.gradient_tolerance = 1e-14;
    so.parameter_tolerance = 1e-12;
    if (options.deadline) so.max_solver_time_in_seconds = seconds_left;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &cp, &summary);
    run.iterations += static_cast<int>(summary.iterations.size());
    run.rounds = round + 1;
    for (std::size_t i = 0; i < n; ++i) w[i] = {xy[2 * i], xy[2 * i + 1]};

    run.violations = measure_violations(problem, w, discs, margin);
    const bool clear_ok = run.violations.clearance_m <= options.violation_tolerance_m;
    const bool curv_ok = run.violations.curvature_m <= options.violation_tolerance_m;
    if (clear_ok && curv_ok) break;
    // Ceres stopped by the clock, or no time for the next round: not converged, the caller keeps the input.
    if (options.deadline && std::chrono::steady_clock::now() >= *options.deadline) {
      run.stopped_by_deadline = true;
      break;
    }
    if (!clear_ok) run.clearance_weight *= options.penalty_growth;
    if (!curv_ok) run.curvature_weight *= options.penalty_growth;
  }
  select_clearance_terms(problem, w, discs, margin, options.obstacle_search_m);
  return run;
}

}  // namespace rescueplan::smoothing::detail
