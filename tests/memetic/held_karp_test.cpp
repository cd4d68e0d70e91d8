#include "heuristics/memetic/held_karp.h"

#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

#include "formulation/random.h"

namespace rescueplan::heuristics::memetic {
namespace {

double tour(const DistanceMatrix& m, const std::vector<std::size_t>& nodes) {
  double t = m(0, nodes.front()) + m(nodes.back(), 0);
  for (std::size_t i = 1; i < nodes.size(); ++i) t += m(nodes[i - 1], nodes[i]);
  return t;
}

TEST(HeldKarp, MatchesAllPermutationsOnAsymmetricMatrices) {
  Rng rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = 9;
    DistanceMatrix m(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) m(i, j) = i == j ? 0.0 : rng.uniform(1.0, 100.0);
    const std::size_t k = 1 + static_cast<std::size_t>(trial % 7);  // 1..7 nodes
    std::vector<std::size_t> nodes(n - 1);
    std::iota(nodes.begin(), nodes.end(), std::size_t{1});
    rng.shuffle(nodes);
    nodes.resize(k);
    const std::vector<std::size_t> order = held_karp_order(m, nodes);
    std::vector<std::size_t> sorted_order = order, perm = nodes;
    std::sort(sorted_order.begin(), sorted_order.end());
    std::sort(perm.begin(), perm.end());
    EXPECT_EQ(sorted_order, perm);
    double best = tour(m, perm);
    while (std::next_permutation(perm.begin(), perm.end())) best = std::min(best, tour(m, perm));
    EXPECT_NEAR(tour(m, order), best, 1e-9) << "trial " << trial;
  }
}

TEST(HeldKarp, RefusesMoreThanSixteenNodes) {
  DistanceMatrix m(20);
  std::vector<std::size_t> nodes(17);
  std::iota(nodes.begin(), nodes.end(), std::size_t{1});
  EXPECT_THROW(held_karp_order(m, nodes), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
