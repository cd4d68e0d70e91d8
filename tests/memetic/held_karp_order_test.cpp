#include <gtest/gtest.h>

#include <cstdlib>

#include "core/random.h"
#include "formulation/exact/held_karp.h"
#include "heuristics/memetic/resequence_route.h"

namespace rescueplan::heuristics::memetic {
namespace {

// exact::held_karp's order, as task nodes; the nodes unchanged when no finite tour exists.
std::vector<std::size_t> reference(const DistanceMatrix& m, const std::vector<std::size_t>& nodes) {
  std::vector<std::size_t> tasks;
  for (std::size_t node : nodes) tasks.push_back(node - 1);
  const exact::Tour tour = exact::held_karp(m, tasks);
  if (tour.order.size() != nodes.size()) return nodes;
  std::vector<std::size_t> order;
  for (std::size_t t : tour.order) order.push_back(t + 1);
  return order;
}

// Small integer coordinates with Manhattan distances (many tours of equal length, so the tie-break shows),
// asymmetric now and then, some pairs unreachable.
DistanceMatrix tie_heavy(Rng& rng, std::size_t nodes, double unreachable_share) {
  std::vector<int> x(nodes), y(nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    x[i] = rng.below(4);
    y[i] = rng.below(4);
  }
  DistanceMatrix m(nodes);
  for (std::size_t i = 0; i < nodes; ++i)
    for (std::size_t j = 0; j < nodes; ++j) {
      if (i == j) continue;
      m(i, j) = std::abs(x[i] - x[j]) + std::abs(y[i] - y[j]) + (rng.bernoulli(0.1) ? 1 : 0);
      if (rng.bernoulli(unreachable_share)) m(i, j) = DistanceMatrix::unreachable;
    }
  return m;
}

TEST(HeldKarpOrder, SameOrderAsExactHeldKarpTiesAndUnreachablePairsIncluded) {
  Rng rng(3);
  int differ_by_input_order = 0, no_tour = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const DistanceMatrix m = tie_heavy(rng, 16, trial % 3 == 0 ? 0.3 : 0.0);
    std::vector<std::size_t> all;
    for (std::size_t t = 1; t < 16; ++t) all.push_back(t);
    rng.shuffle(all);
    const std::size_t k = 1 + static_cast<std::size_t>(rng.below(std::uint64_t{13}));  // 1..13: past the DP's 12 too
    const std::vector<std::size_t> nodes(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k));
    const std::vector<std::size_t> expected = reference(m, nodes);
    ASSERT_EQ(ResequenceRoute::held_karp_order(m, nodes), expected) << "trial " << trial;
    std::vector<std::size_t> other = nodes;
    rng.shuffle(other);
    const std::vector<std::size_t> expected_other = reference(m, other);
    ASSERT_EQ(ResequenceRoute::held_karp_order(m, other), expected_other) << "trial " << trial;
    if (expected_other != expected) ++differ_by_input_order;
    std::vector<std::size_t> tasks;
    for (std::size_t node : nodes) tasks.push_back(node - 1);
    if (exact::held_karp(m, tasks).order.empty()) ++no_tour;
  }
  // The trials reached the cases that matter: ties broken by the input order, and no finite tour.
  EXPECT_GT(differ_by_input_order, 20);
  EXPECT_GT(no_tour, 5);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
