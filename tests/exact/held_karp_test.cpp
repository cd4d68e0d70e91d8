#include "formulation/exact/held_karp.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <numeric>

#include "core/random.h"
#include "formulation/route_cost.h"

namespace rescueplan::exact {
namespace {

constexpr double inf = DistanceMatrix::unreachable;

// Asymmetric, no triangle inequality, some pairs unreachable.
DistanceMatrix random_matrix(Rng& rng, std::size_t n) {
  DistanceMatrix m(n + 1);
  for (std::size_t i = 0; i <= n; ++i)
    for (std::size_t j = 0; j <= n; ++j) m(i, j) = i == j ? 0.0 : rng.bernoulli(0.15) ? inf : rng.uniform(1.0, 100.0);
  return m;
}

double brute_force_length(const DistanceMatrix& m, std::vector<std::size_t> tasks) {
  std::sort(tasks.begin(), tasks.end());
  double best = tasks.empty() ? 0.0 : inf;
  do best = std::min(best, route_length(m, tasks));
  while (std::next_permutation(tasks.begin(), tasks.end()));
  return best;
}

TEST(HeldKarp, MatchesBruteForcePermutationsOnRandomAsymmetricMatrices) {
  Rng rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(rng.below(9));
    const DistanceMatrix m = random_matrix(rng, n + 2);  // two tasks of the matrix left out of the tour
    std::vector<std::size_t> tasks(n);
    std::iota(tasks.begin(), tasks.end(), 0);
    rng.shuffle(tasks);
    const Tour tour = held_karp(m, tasks);
    const double brute = brute_force_length(m, tasks);
    if (brute == inf) {
      EXPECT_EQ(tour.length_m, inf) << "trial " << trial;
      EXPECT_TRUE(tour.order.empty());
      continue;
    }
    EXPECT_NEAR(tour.length_m, brute, 1e-9 * brute) << "trial " << trial;
    std::vector<std::size_t> sorted_order = tour.order, sorted_tasks = tasks;
    std::sort(sorted_order.begin(), sorted_order.end());
    std::sort(sorted_tasks.begin(), sorted_tasks.end());
    EXPECT_EQ(sorted_order, sorted_tasks) << "the order visits every task once";
    EXPECT_NEAR(route_length(m, tour.order), tour.length_m, 1e-9 * brute) << "the order has the stated length";
  }
}

TEST(HeldKarp, EmptySetIsTheZeroTour) {
  const DistanceMatrix m(3, 5.0);
  const Tour tour = held_karp(m, {});
  EXPECT_EQ(tour.length_m, 0.0);
  EXPECT_TRUE(tour.order.empty());
}

TEST(HeldKarp, SubsetTablesAgreeWithSingleTours) {
  Rng rng(11);
  const DistanceMatrix m = random_matrix(rng, 7);
  const SubsetTours tours(m, 7);
  for (TaskMask s = 0; s < (1u << 7); ++s) {
    std::vector<std::size_t> tasks;
    for (std::size_t t = 0; t < 7; ++t)
      if (s >> t & 1) tasks.push_back(t);
    EXPECT_EQ(tours.length(s), held_karp(m, tasks).length_m) << "mask " << s;
  }
}

// (From the memetic solver's former copy.) A random subset of a larger asymmetric matrix, every pair
// reachable: the order is a permutation of exactly those tasks and as short as the best permutation.
TEST(HeldKarp, OrderOfASubsetIsAnOptimalPermutationOfIt) {
  Rng rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = 8;
    DistanceMatrix m(n + 1);
    for (std::size_t i = 0; i <= n; ++i)
      for (std::size_t j = 0; j <= n; ++j) m(i, j) = i == j ? 0.0 : rng.uniform(1.0, 100.0);
    const std::size_t k = 1 + static_cast<std::size_t>(trial % 7);  // 1..7 tasks
    std::vector<std::size_t> tasks(n);
    std::iota(tasks.begin(), tasks.end(), std::size_t{0});
    rng.shuffle(tasks);
    tasks.resize(k);
    const Tour tour = held_karp(m, tasks);
    std::vector<std::size_t> sorted_order = tour.order, sorted_tasks = tasks;
    std::sort(sorted_order.begin(), sorted_order.end());
    std::sort(sorted_tasks.begin(), sorted_tasks.end());
    EXPECT_EQ(sorted_order, sorted_tasks);
    EXPECT_NEAR(route_length(m, tour.order), brute_force_length(m, tasks), 1e-9) << "trial " << trial;
    EXPECT_NEAR(tour.length_m, route_length(m, tour.order), 1e-9) << "trial " << trial;
  }
}

// Small integer coordinates with Manhattan distances (many tours of equal length, so the tie-break shows),
// asymmetric now and then, some pairs unreachable.
DistanceMatrix tie_heavy(Rng& rng, std::size_t nodes, double unreachable_share) {
  std::vector<int> x(nodes), y(nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    x[i] = static_cast<int>(rng.below(4));
    y[i] = static_cast<int>(rng.below(4));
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

// The single tour (held_karp pulls over the set bits) is SubsetTours' tour of the whole set (which pushes),
// the same order among tours of equal length, in every input order: the memetic's search depends on it.
TEST(HeldKarp, SingleTourIsTheSubsetTablesTourTiesIncluded) {
  Rng rng(3);
  int differ_by_input_order = 0, no_tour = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const DistanceMatrix m = tie_heavy(rng, 16, trial % 3 == 0 ? 0.3 : 0.0);
    std::vector<std::size_t> all;
    for (std::size_t t = 0; t < 15; ++t) all.push_back(t);
    rng.shuffle(all);
    const std::size_t k = 1 + static_cast<std::size_t>(rng.below(std::uint64_t{13}));
    std::vector<std::size_t> tasks(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k));
    std::vector<std::size_t> first_order;
    for (int round = 0; round < 2; ++round) {
      DistanceMatrix sub(k + 1);
      for (std::size_t i = 0; i <= k; ++i)
        for (std::size_t j = 0; j <= k; ++j) sub(i, j) = m(i == 0 ? 0 : tasks[i - 1] + 1, j == 0 ? 0 : tasks[j - 1] + 1);
      const SubsetTours tours(sub, k);
      const TaskMask whole = static_cast<TaskMask>((std::size_t{1} << k) - 1);
      std::vector<std::size_t> expected;
      for (std::size_t local : tours.order(whole)) expected.push_back(tasks[local]);
      const Tour tour = held_karp(m, tasks);
      ASSERT_EQ(tour.order, expected) << "trial " << trial;
      if (std::isfinite(tours.length(whole))) {
        ASSERT_EQ(tour.length_m, tours.length(whole)) << "trial " << trial;
      } else {
        ASSERT_FALSE(std::isfinite(tour.length_m)) << "trial " << trial;
      }
      if (round == 0) {
        first_order = tour.order;
        no_tour += tour.order.empty();
      } else {
        differ_by_input_order += tour.order != first_order;
      }
      rng.shuffle(tasks);
    }
  }
  // The trials reached the cases that matter: ties broken by the input order, and no finite tour.
  EXPECT_GT(differ_by_input_order, 20);
  EXPECT_GT(no_tour, 5);
}

TEST(HeldKarp, RefusesRepeatedOrOutOfRangeTasksAndTooManyTasks) {
  const DistanceMatrix m(30, 1.0);
  const std::vector<std::size_t> repeated{1, 1};
  const std::vector<std::size_t> outside{29};
  std::vector<std::size_t> many(held_karp_max_tasks + 1);
  std::iota(many.begin(), many.end(), 0);
  EXPECT_THROW(held_karp(m, repeated), std::invalid_argument);
  EXPECT_THROW(held_karp(m, outside), std::invalid_argument);
  EXPECT_THROW(held_karp(m, many), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan::exact
