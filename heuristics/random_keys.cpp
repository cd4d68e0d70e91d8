#include "heuristics/random_keys.h"

#include <algorithm>
#include <numeric>

namespace rescueplan::heuristics {

std::vector<std::size_t> decode_random_keys(std::span<const double> keys) {
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  return order;
}

std::vector<double> identity_keys(std::size_t n) {
  std::vector<double> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
  return keys;
}

}  // namespace rescueplan::heuristics
