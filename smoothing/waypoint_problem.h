#pragma once
// Internal: the waypoint optimisation problem shared by the Ceres solve and the Ipopt cross-check. No Ceres
// types here.

#include <cstddef>
#include <span>
#include <vector>

#include "geometry/point.h"
#include "smoothing/smoother.h"

namespace rescueplan::smoothing::detail {

struct ClearanceTerm {
  std::size_t index = 0;        // the waypoint, or the first point of the segment (midpoint terms)
  geometry::Point center;
  double target = 0.0;          // inflated radius + margin
};

struct WaypointProblem {
  std::vector<geometry::Point> reference;
  std::vector<char> fixed;                  // per waypoint
  std::vector<std::size_t> fixed_positions; // waypoint index of each input fixed point
  std::vector<char> loop_seeded;            // per leg
  double smoothness_weight = 1.0, length_weight = 0.1, reference_weight = 0.01;
  double curvature_radius = 0.0;            // the target radius (with slack); 0 = no curvature terms
  std::vector<ClearanceTerm> point_terms, midpoint_terms;
};

// The resampled (and, where asked, loop-seeded) waypoints with their problem; reference = waypoints.
WaypointProblem prepare_problem(const SmoothingInput& input, const SmoothingOptions& options);

// 1/2 sum of squared smoothness, length and reference residuals (Ceres' cost convention).
double base_objective(const WaypointProblem& problem, std::span<const geometry::Point> waypoints);

// Clearance terms for every (waypoint or midpoint, disc) pair within target + search of each other.
void select_clearance_terms(WaypointProblem& problem, std::span<const geometry::Point> waypoints,
                            std::span<const geometry::Disc> discs, double margin, double search);

struct Violations {
  double clearance_m = 0.0;  // largest target - distance over every waypoint, midpoint and disc (>= 0)
  double curvature_m = 0.0;  // largest curvature g over every segment (>= 0)
};
Violations measure_violations(const WaypointProblem& problem, std::span<const geometry::Point> waypoints,
                              std::span<const geometry::Disc> discs, double margin);

struct CeresRun {
  int iterations = 0;
  int rounds = 0;
  double clearance_weight = 0.0, curvature_weight = 0.0;
  Violations violations;
  bool stopped_by_deadline = false;  // options.deadline passed before the continuation ended
};

// Penalty continuation: solve, measure, raise the weight of each violated kind, until within tolerance.
CeresRun solve_with_ceres(WaypointProblem& problem, std::vector<geometry::Point>& waypoints,
                          std::span<const geometry::Disc> discs, double margin, const SmoothingOptions& options);

}  // namespace rescueplan::smoothing::detail
