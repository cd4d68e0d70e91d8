#pragma once
// Internal to lower_bounds: the walk-relaxation Lagrangian bound on total distance, for any number of tasks
// (docs/exact.md, "Walk relaxation").

#include <chrono>
#include <optional>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/instance.h"

namespace rescueplan::exact::detail {

struct WalkType {
  const DistanceMatrix* closed = nullptr;  // the type's matrix closed under shortest paths (node 0 = base)
  double payload_kg = 0.0;
  double range_m = 0.0;
  int count = 0;
};

// max over the multipliers tried of L(y) = sum_t y_t + sum_k min(count_k, n) min(0, least reduced cost of a
// walk of type k), lowered for rounding; every value is a valid lower bound on the least total distance.
// `floor` (the best other bound) and `upper_bound` (a known plan's distance, or +infinity) only set the
// subgradient step sizes. Past `deadline` the ascent stops with the best value so far, valid as every one is.
double walk_lagrangian_bound(const std::vector<WalkType>& types, const std::vector<Task>& tasks, double floor,
                             double upper_bound,
                             const std::optional<std::chrono::steady_clock::time_point>& deadline = std::nullopt);

}  // namespace rescueplan::exact::detail
