#include "heuristics/memetic/crossover.h"

#include <algorithm>

namespace rescueplan::heuristics::memetic {

std::vector<std::size_t> order_crossover(const std::vector<std::size_t>& first, const std::vector<std::size_t>& second,
                                         Rng& rng) {
  const std::size_t n = first.size();
  if (n < 2) return first;
  const std::size_t start = rng.below(std::uint64_t{n});
  std::size_t end = rng.below(std::uint64_t{n});
  while (end == start) end = rng.below(std::uint64_t{n});
  const std::size_t max_node = *std::max_element(first.begin(), first.end());
  std::vector<bool> taken(max_node + 1, false);
  std::vector<std::size_t> child(n, 0);
  for (std::size_t k = start; k % n != (end + 1) % n; ++k) {
    child[k % n] = first[k % n];
    taken[first[k % n]] = true;
  }
  std::size_t at = (end + 1) % n;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t node = second[(end + 1 + k) % n];
    if (taken[node]) continue;
    child[at] = node;
    at = (at + 1) % n;
  }
  return child;
}

}  // namespace rescueplan::heuristics::memetic
