#pragma once
// Random-key decoding (Bean 1994), as the paper uses it for CMA-ES: a real vector's ranking is a permutation.

#include <cstddef>
#include <span>
#include <vector>

namespace rescueplan::heuristics {

// The indices of `keys` in ascending order of key; equal keys keep their index order (stable), so decoding is
// deterministic. Example: {0.7, 0.1, 0.4} -> {1, 2, 0}.
std::vector<std::size_t> decode_random_keys(std::span<const double> keys);

// Keys that decode to the identity order 0, 1, ..., n-1: (i + 0.5) / n.
std::vector<double> identity_keys(std::size_t n);

}  // namespace rescueplan::heuristics
