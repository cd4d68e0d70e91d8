#include "formulation/exact/held_karp.h"

#include <algorithm>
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
