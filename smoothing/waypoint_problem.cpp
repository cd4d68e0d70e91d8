#include "smoothing/waypoint_problem.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "geometry/obstacle_field.h"
#include "smoothing/cost_terms.h"
#include "smoothing/turn_loops.h"

namespace rescueplan::smoothing::detail {
namespace {

using geometry::Point;

double curvature_g(std::span<const Point> w, std::size_t i, double radius) {
  // Segment i..i+1; its ends turn unless they are the path's ends.
  const std::size_t n = w.size();
  const double pa[2] = {i > 0 ? w[i - 1].x : 0.0, i > 0 ? w[i - 1].y : 0.0};
  const double pb[2] = {w[i].x, w[i].y}, pc[2] = {w[i + 1].x, w[i + 1].y};
  const double pd[2] = {i + 2 < n ? w[i + 2].x : 0.0, i + 2 < n ? w[i + 2].y : 0.0};
  double need = 0.0;
  if (i > 0) need += terms::half_turn_tangent(pa, pb, pc);
  if (i + 2 < n) need += terms::half_turn_tangent(pb, pc, pd);
  return radius * need - terms::segment_length(pb, pc);
}

// The discs that may come within `distance` of waypoint i or of the midpoint of segment i (increasing), so
// that the terms are selected in the same order as by a scan of every disc, at a cost that does not grow
// with the number of discs on the map.
std::vector<std::size_t> candidates(const geometry::ObstacleField& field, std::span<const Point> w, std::size_t i,
                                    double distance) {
  std::vector<std::size_t> out = field.near(w[i], distance);
  if (i + 1 < w.size()) {
    const std::vector<std::size_t> mid = field.near(0.5 * (w[i] + w[i + 1]), distance);
    std::vector<std::size_t> both;
    std::set_union(out.begin(), out.end(), mid.begin(), mid.end(), std::back_inserter(both));
    out = std::move(both);
  }
  return out;
}

}  // namespace

WaypointProblem prepare_problem(const SmoothingInput& input, const SmoothingOptions& options) {
  WaypointProblem problem;
  problem.smoothness_weight = options.smoothness_weight;
  problem.length_weight = options.length_weight;
  problem.reference_weight = options.reference_weight;
  problem.curvature_radius = input.min_turn_radius_m > 0.0 ? input.min_turn_radius_m * (1.0 + options.curvature_slack) : 0.0;

  // Keep every input vertex and split each segment into equal pieces no longer than spacing_m, so the
  // initial waypoints are exactly the input path (as clear as it is).
  std::vector<Point>& w = problem.reference;
  std::vector<char> is_fixed_input(input.path.size(), 0);
  for (std::size_t f : input.fixed_indices) is_fixed_input[f] = 1;
  for (std::size_t i = 0; i < input.path.size(); ++i) {
    if (i > 0) {
      const Point a = input.path[i - 1], b = input.path[i];
      const int pieces = std::max(1, static_cast<int>(std::ceil(geometry::distance(a, b) / options.spacing_m)));
      for (int k = 1; k < pieces; ++k) {
        w.push_back(a + (static_cast<double>(k) / pieces) * (b - a));
        problem.fixed.push_back(0);
      }
    }
    // A repeated point would make a zero-length segment: drop it if free, or let a fixed one replace a
    // free predecessor.
    if (!w.empty() && w.back() == input.path[i]) {
      if (!is_fixed_input[i]) continue;
      if (!problem.fixed.back()) {
        w.pop_back();
        problem.fixed.pop_back();
      }
    }
    if (is_fixed_input[i]) problem.fixed_positions.push_back(w.size());
    w.push_back(input.path[i]);
    problem.fixed.push_back(is_fixed_input[i]);
  }
  problem.loop_seeded.assign(input.fixed_indices.size() - 1, 0);
  if (options.seed_turn_loops && input.min_turn_radius_m > 0.0) seed_turn_loops(problem, input, options);
  return problem;
}

double base_objective(const WaypointProblem& problem, std::span<const Point> w) {
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Point d = w[i - 1] - 2.0 * w[i] + w[i + 1];
    total += problem.smoothness_weight * geometry::dot(d, d);
  }
  for (std::size_t i = 1; i < w.size(); ++i) {
    const Point d = w[i] - w[i - 1];
    total += problem.length_weight * geometry::dot(d, d);
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (problem.fixed[i]) continue;
    const Point d = w[i] - problem.reference[i];
    total += problem.reference_weight * geometry::dot(d, d);
  }
  return 0.5 * total;
}

void select_clearance_terms(WaypointProblem& problem, std::span<const Point> w, std::span<const geometry::Disc> discs,
                            double margin, double search) {
  problem.point_terms.clear();
  problem.midpoint_terms.clear();
  const geometry::ObstacleField field(std::vector<geometry::Disc>(discs.begin(), discs.end()));
  for (std::size_t i = 0; i < w.size(); ++i) {
    for (const std::size_t k : candidates(field, w, i, margin + search)) {
      const geometry::Disc& d = discs[k];
      const double target = d.radius + margin;
      if (!problem.fixed[i] && geometry::distance(w[i], d.center) < target + search)
        problem.point_terms.push_back({i, d.center, target});
      if (i + 1 < w.size() && !(problem.fixed[i] && problem.fixed[i + 1]) &&
          geometry::distance(0.5 * (w[i] + w[i + 1]), d.center) < target + search)
        problem.midpoint_terms.push_back({i, d.center, target});
    }
  }
}

Violations measure_violations(const WaypointProblem& problem, std::span<const Point> w,
                              std::span<const geometry::Disc> discs, double margin) {
  Violations v;
  const geometry::ObstacleField field(std::vector<geometry::Disc>(discs.begin(), discs.end()));
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (problem.fixed[i] && (i + 1 == w.size() || problem.fixed[i + 1])) continue;
    for (const std::size_t k : candidates(field, w, i, margin)) {
      const geometry::Disc& d = discs[k];
      const double target = d.radius + margin;
      if (!problem.fixed[i]) v.clearance_m = std::max(v.clearance_m, target - geometry::distance(w[i], d.center));
      if (i + 1 < w.size())
        v.clearance_m = std::max(v.clearance_m, target - geometry::distance(0.5 * (w[i] + w[i + 1]), d.center));
    }
  }
  if (problem.curvature_radius > 0.0)
    for (std::size_t i = 0; i + 1 < w.size(); ++i)
      v.curvature_m = std::max(v.curvature_m, curvature_g(w, i, problem.curvature_radius));
  return v;
}

}  // namespace rescueplan::smoothing::detail
