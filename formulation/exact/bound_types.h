#pragma once
// Internal to lower_bounds: what several bounds share, the per-type matrices closed under shortest paths
// and the shortest tour of a task pair.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/instance.h"

namespace rescueplan::exact::detail {

// Shortest paths (Floyd-Warshall): the bounds below need the triangle inequality, which a raw matrix may lack.
// Blocked by tiles of 64 x 64 (Venkataraman, Sahni and Mukhopadhyaya's cache-friendly order): the plain
// triple loop sweeps the whole matrix once per k, 10^3 sweeps of 8 MB at 1,000 tasks, seconds of memory
// traffic; tiles stay in cache and the inner loop vectorises. Rows with no way to k are skipped (inf + x never
// lowers a distance). The minima may be summed in another order than the plain loop's (a few ulps), which
// the bounds' 1e-12 lowering covers.
// With a deadline it stops between blocks of k once that has passed and returns false: `m` is then not
// closed, and no bound may be taken from it.
inline bool close_under_shortest_paths(DistanceMatrix& m,
                                       const std::optional<std::chrono::steady_clock::time_point>& deadline) {
  const std::size_t n = m.size();
  if (n == 0) return true;
  constexpr std::size_t tile = 64;
  double* d = &m(0, 0);
  const auto relax = [d, n](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
      const double* via = d + k * n;
      for (std::size_t i = i0; i < i1; ++i) {
        const double to_k = d[i * n + k];
        if (to_k == std::numeric_limits<double>::infinity()) continue;
        double* row = d + i * n;
        for (std::size_t j = j0; j < j1; ++j) row[j] = std::min(row[j], to_k + via[j]);
      }
    }
  };
  for (std::size_t k0 = 0; k0 < n; k0 += tile) {
    if (deadline && std::chrono::steady_clock::now() >= *deadline) return false;
    const std::size_t k1 = std::min(n, k0 + tile);
    relax(k0, k1, k0, k1, k0, k1);  // the diagonal tile first, then its row and column, then the rest
    for (std::size_t j0 = 0; j0 < n; j0 += tile)
      if (j0 != k0) relax(k0, k1, j0, std::min(n, j0 + tile), k0, k1);
    for (std::size_t i0 = 0; i0 < n; i0 += tile)
      if (i0 != k0) relax(i0, std::min(n, i0 + tile), k0, k1, k0, k1);
    for (std::size_t i0 = 0; i0 < n; i0 += tile)
      if (i0 != k0)
        for (std::size_t j0 = 0; j0 < n; j0 += tile)
          if (j0 != k0) relax(i0, std::min(n, i0 + tile), j0, std::min(n, j0 + tile), k0, k1);
  }
  return true;
}

inline DistanceMatrix shortest_paths(DistanceMatrix m) {
  close_under_shortest_paths(m, std::nullopt);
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
