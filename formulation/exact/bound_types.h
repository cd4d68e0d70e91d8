#pragma once
// Internal to lower_bounds: what several bounds share, the per-type matrices closed under shortest paths
// and the shortest tour of a task pair.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/instance.h"

namespace rescueplan::exact::detail {

// Shortest paths (Floyd-Warshall): the bounds below need the triangle inequality, which a raw matrix may lack.
// Rows by pointer, and rows i with no way to k skipped, so the inner loop vectorises: n^3 is 10^9 steps at
// 1,000 tasks, seconds through operator() and a fraction of one this way. The same minima in the same order.
inline DistanceMatrix shortest_paths(DistanceMatrix m) {
  const std::size_t n = m.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double* via = &m(k, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const double to_k = m(i, k);
      if (to_k == std::numeric_limits<double>::infinity()) continue;  // inf + x never lowers a distance
      double* row = &m(i, 0);
      for (std::size_t j = 0; j < n; ++j) row[j] = std::min(row[j], to_k + via[j]);
    }
  }
  return m;
}

// Per vehicle type (with count > 0): its closed matrix and the data the size-free bounds read.
struct TypeData {
  const VehicleType* type = nullptr;
  DistanceMatrix closed;
};


// Can type `k` carry task set {i, j} on one route? Its shortest such tour (either order, closed matrix), or
// +infinity when the pair overloads the payload or no such tour fits the range.
inline double pair_tour(const TypeData& k, const std::vector<Task>& tasks, std::size_t i, std::size_t j) {
  if (tasks[i].demand_kg + tasks[j].demand_kg > k.type->payload_kg) return std::numeric_limits<double>::infinity();
  const DistanceMatrix& c = k.closed;
  const double a = c(0, i + 1) + c(i + 1, j + 1) + c(j + 1, 0);
  const double b = c(0, j + 1) + c(j + 1, i + 1) + c(i + 1, 0);
  const double tour = std::min(a, b);
  return std::isfinite(tour) && tour <= k.type->range_m ? tour : std::numeric_limits<double>::infinity();
}

}  // namespace rescueplan::exact::detail
