#pragma once
// The memetic search reads its distance matrices at random: a task's insertion costs into a route (SWAP*),
// the legs beside a task's neighbours (relocate, 2-opt*). With the tasks numbered as the instance gives
// them, the members of one route lie anywhere in a row, so each read is a cache line of its own; at 1,000
// tasks a matrix is 8 MB, beyond the core's cache, and SWAP*'s insertion loop waited on memory most of its
// time. Numbered along a Hilbert curve through their positions, tasks that are close in the plane are close
// in the rows, and a route's legs share cache lines. The search runs on the renumbered copy, with ties
// among equally close neighbours ranked by the instance's own numbering (SearchData's tie_rank), and its
// routes are numbered back (run_memetic). The copy's matrices are a second n x n pair for the run's length.

#include <cstddef>
#include <span>
#include <vector>

#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::heuristics::memetic {

// Below this many tasks a matrix (8 (n + 1)^2 bytes) stays in a core's cache, and the order is kept.
inline constexpr std::size_t spatial_order_min_tasks = 200;

// order[k]: the instance's index of the task that comes k-th along a Hilbert curve over the tasks' bounding
// box (ties, tasks on one point, by index). A pure function of the positions.
std::vector<std::size_t> hilbert_order(const Instance& instance);

// The instance and its travel matrices with the tasks listed in `order` (a permutation of the task
// indices): task k of the copy is task order[k] of the original, and node k + 1 of a copied matrix is node
// order[k] + 1. Fixed distances are reordered alike.
struct Reordered {
  Instance instance;
  TravelMatrices travel;
  std::vector<std::size_t> original_node;  // per node of the copy (0 the base), the original's node
};
Reordered reorder_tasks(const Instance& instance, const TravelMatrices& travel, std::span<const std::size_t> order);

}  // namespace rescueplan::heuristics::memetic
