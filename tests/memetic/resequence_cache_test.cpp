#include "heuristics/memetic/resequence_cache.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "heuristics/memetic/resequence_route.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

// Manhattan distances on a 4 x 4 grid (the base a corner): many tours of equal length, so that the tie-break
// of exact::held_karp shows.
DistanceMatrix grid_matrix() {
  DistanceMatrix m(17);
  const auto x = [](std::size_t node) { return node == 0 ? 0 : static_cast<int>((node - 1) % 4); };
  const auto y = [](std::size_t node) { return node == 0 ? 0 : static_cast<int>((node - 1) / 4); };
  for (std::size_t i = 0; i < 17; ++i)
    for (std::size_t j = 0; j < 17; ++j) m(i, j) = std::abs(x(i) - x(j)) + std::abs(y(i) - y(j)) + (i == j ? 0 : 1);
  return m;
}

// k distinct task nodes of 1..16 in random order.
std::vector<std::size_t> random_nodes(Rng& rng, std::size_t k) {
  std::vector<std::size_t> all;
  for (std::size_t t = 1; t <= 16; ++t) all.push_back(t);
  rng.shuffle(all);
  return {all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k)};
}

TEST(ResequenceCache, KeyIsTheOrderBecauseTheSameSetInAnotherOrderMayGetAnotherOptimalOrder) {
  const DistanceMatrix m = grid_matrix();
  Rng rng(1);
  bool differ = false;
  for (int trial = 0; trial < 200 && !differ; ++trial) {
    std::vector<std::size_t> nodes = random_nodes(rng, 6);
    const std::vector<std::size_t> first = ResequenceRoute::held_karp_order(m, nodes);
    rng.shuffle(nodes);
    differ = ResequenceRoute::held_karp_order(m, nodes) != first;
  }
  EXPECT_TRUE(differ);
}

TEST(ResequenceCache, OptimalOrderEqualsTheUncachedOrderOnRandomRoutes) {
  std::int64_t hits = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Instance inst = testing::small_instance(seed, 12, 3, 2);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 6);
    Rng rng(seed);
    for (int trial = 0; trial < 400; ++trial) {
      // The second pass over the same routes is answered by the cache.
      const SearchSolution s(data, testing::random_routes(data, rng));
      for (int pass = 0; pass < 2; ++pass)
        for (std::size_t r = 0; r < s.num_routes(); ++r) {
          const std::vector<std::size_t> nodes = s.tasks_of(r);
          ASSERT_EQ(ResequenceRoute::optimal_order(s, r), ResequenceRoute::held_karp_order(s.route(r).matrix(), nodes))
              << "seed " << seed << " trial " << trial << " route " << r;
        }
    }
    hits += data.resequence_cache().hits();
  }
  EXPECT_GT(hits, 0);
}

TEST(ResequenceCache, FullCacheAnswersOnlyWhatItWasGiven) {
  const DistanceMatrix m = grid_matrix();
  ResequenceCache cache(1);  // 2 buckets of 2: every insertion past the fourth replaces an entry
  Rng rng(7);
  // A small pool, so that keys come back after eviction, of sets each in two orders that Held-Karp orders
  // differently: a cache keyed by the set alone would answer one for the other.
  std::vector<std::vector<std::size_t>> seen;
  while (seen.size() < 12) {
    std::vector<std::size_t> nodes = random_nodes(rng, 3 + static_cast<std::size_t>(rng.below(std::uint64_t{6})));
    std::vector<std::size_t> other = nodes;
    rng.shuffle(other);
    if (ResequenceRoute::held_karp_order(m, nodes) == ResequenceRoute::held_karp_order(m, other)) continue;
    seen.push_back(nodes);
    seen.push_back(other);
  }
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::vector<std::size_t>& nodes = seen[rng.below(std::uint64_t{seen.size()})];
    const std::size_t type = rng.below(std::uint64_t{2});  // the same nodes under two types are two keys
    const std::uint64_t hash = ResequenceCache::hash(type, nodes);
    const std::vector<std::size_t> expected = ResequenceRoute::held_karp_order(m, nodes);
    std::vector<std::size_t> order;
    if (cache.find(type, nodes, hash, order)) {
      ++hits;
      ASSERT_EQ(order, expected) << "trial " << trial;
    } else {
      ++misses;
      cache.insert(type, nodes, hash, expected);
      ASSERT_TRUE(cache.find(type, nodes, hash, order));
      ASSERT_EQ(order, expected);
    }
  }
  EXPECT_GT(hits, 0);
  EXPECT_GT(misses, 100);  // the cache was full and kept replacing
}

TEST(ResequenceCache, SameHashOtherKeyIsNoHit) {
  ResequenceCache cache(1);
  const std::vector<std::size_t> a{1, 2, 3}, b{3, 2, 1};
  cache.insert(0, a, 42, a);
  std::vector<std::size_t> order;
  EXPECT_FALSE(cache.find(0, b, 42, order));  // a forced hash collision: the nodes decide
  EXPECT_FALSE(cache.find(1, a, 42, order));  // and the type
  EXPECT_TRUE(cache.find(0, a, 42, order));
}

TEST(ResequenceCache, KeepsOnlyShortRoutesOfSmallNodes) {
  EXPECT_FALSE(ResequenceCache::keeps(std::vector<std::size_t>{}));
  EXPECT_TRUE(ResequenceCache::keeps(std::vector<std::size_t>(ResequenceCache::max_nodes, 5)));
  EXPECT_FALSE(ResequenceCache::keeps(std::vector<std::size_t>(ResequenceCache::max_nodes + 1, 5)));
  EXPECT_FALSE(ResequenceCache::keeps(std::vector<std::size_t>{1, 70000}));
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
