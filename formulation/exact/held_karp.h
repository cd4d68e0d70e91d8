#pragma once
// Held-Karp: shortest closed tours from the base through task subsets, by dynamic programming over bitmasks.
// Exact for any matrix (asymmetric, no triangle inequality needed; unreachable pairs are +infinity).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/distance_matrix.h"

namespace rescueplan::exact {

// Bit t set: task t (0-based, matrix index t + 1) is in the set.
using TaskMask = std::uint32_t;

// The largest task count the bitmask tables accept: 2^20 x 20 states, about 190 MB.
inline constexpr std::size_t held_karp_max_tasks = 20;

struct Tour {
  double length_m = std::numeric_limits<double>::infinity();  // +infinity when no finite tour exists
  std::vector<std::size_t> order;                              // 0-based task indices, visiting order
};

// The shortest tour base -> every task of `tasks` once -> base, by `m` (index 0 the base, t + 1 task t).
// Empty `tasks`: length 0. Throws std::invalid_argument beyond held_karp_max_tasks tasks or for repeated
// or out-of-range indices. Time O(2^k k^2), memory O(2^k k) for k tasks.
Tour held_karp(const DistanceMatrix& m, std::span<const std::size_t> tasks);

// Optimal tours of all 2^n subsets of tasks 0..n-1 at once (one Held-Karp table): what the exact
// allocation reads, once per travel matrix.
class SubsetTours {
 public:
  // Tasks 0..num_tasks-1 of `m`; throws std::invalid_argument beyond held_karp_max_tasks.
  SubsetTours(const DistanceMatrix& m, std::size_t num_tasks);

  std::size_t num_tasks() const { return n_; }
  // The optimal tour length through exactly the tasks of `s`; 0 for the empty set.
  double length(TaskMask s) const { return best_[s]; }
  // One optimal visiting order (empty when the length is infinite).
  std::vector<std::size_t> order(TaskMask s) const;

 private:
  std::size_t n_ = 0;
  std::vector<double> best_;          // by mask
  std::vector<std::uint8_t> last_;    // by mask: the last task of an optimal tour
  std::vector<std::uint8_t> parent_;  // by (mask, last): the task before `last` on a shortest path
};

}  // namespace rescueplan::exact
