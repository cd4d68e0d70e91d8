#include "heuristics/memetic/nearest_neighbour_tour.h"

#include <numeric>

namespace rescueplan::heuristics::memetic {

std::vector<std::size_t> nearest_neighbour_tour(const SearchData& data, Rng& rng) {
  const std::size_t n = data.num_tasks();
  std::vector<std::size_t> fallback(n);
  std::iota(fallback.begin(), fallback.end(), std::size_t{1});
  rng.shuffle(fallback);
  std::vector<char> visited(n + 1, 0);
  std::vector<std::size_t> tour;
  tour.reserve(n);
  std::size_t next_fallback = 0;
  for (std::size_t node = n > 0 ? fallback[0] : 0; node != 0;) {
    tour.push_back(node);
    visited[node] = 1;
    std::size_t next = 0;
    for (std::size_t v : data.neighbours(node))  // nearest first
      if (!visited[v]) {
        next = v;
        break;
      }
    while (next == 0 && next_fallback < n)
      if (!visited[fallback[next_fallback++]]) next = fallback[next_fallback - 1];
    node = next;
  }
  return tour;
}

}  // namespace rescueplan::heuristics::memetic
