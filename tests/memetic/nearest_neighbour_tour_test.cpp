// The nearest-neighbour giant tour that starts each population, and the granular neighbour lists it walks.

#include "heuristics/memetic/nearest_neighbour_tour.h"

#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

TEST(NearestNeighbourTour, VisitsEveryTaskOnceByItsNearestUnvisitedNeighbour) {
  int jumps = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Instance inst = testing::small_instance(seed, 30 + static_cast<int>(seed), 10, 5);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 3 + static_cast<int>(seed % 4));  // short lists: the fallback is used
    Rng rng(seed);
    const std::vector<std::size_t> tour = nearest_neighbour_tour(data, rng);
    std::vector<std::size_t> sorted(tour);
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::size_t> all(data.num_tasks());
    std::iota(all.begin(), all.end(), std::size_t{1});
    ASSERT_EQ(sorted, all) << "seed " << seed;
    std::vector<char> visited(data.num_tasks() + 1, 0);
    for (std::size_t k = 0; k + 1 < tour.size(); ++k) {
      visited[tour[k]] = 1;
      const auto& near = data.neighbours(tour[k]);
      const auto first = std::find_if(near.begin(), near.end(), [&](std::size_t v) { return !visited[v]; });
      if (first == near.end()) {
        ++jumps;
        continue;
      }
      EXPECT_EQ(tour[k + 1], *first) << "seed " << seed << " step " << k;
    }
    Rng again(seed);
    EXPECT_EQ(nearest_neighbour_tour(data, again), tour);
  }
  EXPECT_GT(jumps, 0);  // the fallback order was exercised
}

TEST(SearchData, NeighboursAreTheNearestByClosenessThenIndex) {
  const Instance inst = testing::small_instance(4, 25, 8, 4);
  const TravelMatrices tm = testing::euclidean(inst);
  for (int k : {1, 5, 24, 40}) {
    const SearchData data(inst, tm, k);
    for (std::size_t i = 1; i <= data.num_tasks(); ++i) {
      auto closeness = [&](std::size_t j) {
        return std::min(tm.air(i, j) + tm.air(j, i), tm.ground(i, j) + tm.ground(j, i));
      };
      std::vector<std::size_t> expected;
      for (std::size_t j = 1; j <= data.num_tasks(); ++j)
        if (j != i) expected.push_back(j);
      std::stable_sort(expected.begin(), expected.end(), [&](std::size_t a, std::size_t b) { return closeness(a) < closeness(b); });
      expected.resize(std::min<std::size_t>(static_cast<std::size_t>(k), data.num_tasks() - 1));
      EXPECT_EQ(data.neighbours(i), expected) << "task " << i << " k " << k;
    }
  }
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
