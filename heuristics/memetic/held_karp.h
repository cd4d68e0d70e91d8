#pragma once
// Exact shortest tour base -> nodes (any order) -> base by Held-Karp's bitmask dynamic programme,
// O(2^k k^2) time and O(2^k k) memory for k nodes; asymmetric matrices allowed. A local copy for the memetic
// solver (formulation/exact has its own on another branch).

#include <cstddef>
#include <span>
#include <vector>

#include "formulation/distance_matrix.h"

namespace rescueplan::heuristics::memetic {

inline constexpr std::size_t held_karp_max_nodes = 16;

// The nodes (matrix indices, base 0 excluded) in an optimal visiting order; ties keep the lowest DP index.
// Throws std::invalid_argument for more than held_karp_max_nodes nodes.
std::vector<std::size_t> held_karp_order(const DistanceMatrix& m, std::span<const std::size_t> nodes);

}  // namespace rescueplan::heuristics::memetic
