#include "heuristics/memetic/split.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

using testing::brute_force_split;

// The split's own value of its routes, in the brute force's terms.
testing::SplitValue value_of(const SearchData& data, const CostEvaluator& ce, const std::vector<std::vector<std::size_t>>& routes) {
  SearchSolution s(data, routes);
  double sum = 0.0;
  for (std::size_t r = 0; r < s.num_routes(); ++r) sum += s.route(r).stats().length_m + ce.route_penalty(s.route(r).stats(), *s.route(r).profile);
  if (ce.objective() == Objective::makespan) return {s.makespan(), s.total_distance()};
  return {sum, s.makespan()};
}

// The routes are the tour cut into pieces: every task of the tour in exactly one route, each non-empty route
// a contiguous stretch of the tour in its order, and no type given more routes than it has vehicles.
void expect_contiguous_pieces(const std::vector<std::size_t>& tour, const std::vector<std::vector<std::size_t>>& routes,
                              const SearchData& data) {
  std::vector<int> seen(data.num_tasks() + 1, 0);
  std::vector<int> routes_of_type(data.num_types(), 0);
  for (std::size_t v = 0; v < routes.size(); ++v) {
    const auto& route = routes[v];
    if (route.empty()) continue;
    ++routes_of_type[data.vehicle(v).type];
    const auto at = std::find(tour.begin(), tour.end(), route.front());
    ASSERT_NE(at, tour.end()) << "route " << v << " serves task node " << route.front() << ", not in the tour";
    const auto start = static_cast<std::size_t>(at - tour.begin());
    ASSERT_LE(start + route.size(), tour.size()) << "route " << v << " runs past the end of the tour";
    for (std::size_t k = 0; k < route.size(); ++k) {
      EXPECT_EQ(route[k], tour[start + k]) << "route " << v << " is not a contiguous piece of the tour at " << k;
      ++seen[route[k]];
    }
  }
  for (std::size_t node : tour) EXPECT_EQ(seen[node], 1) << "task node " << node;
  int total = 0;
  for (int c : seen) total += c;
  EXPECT_EQ(total, static_cast<int>(tour.size()));
  for (std::size_t k = 0; k < data.num_types(); ++k) EXPECT_LE(routes_of_type[k], data.type_count(k)) << "type " << k;
}

// 3 to 7 of the instance's tasks in a random order: a giant tour to split.
std::vector<std::size_t> random_tour(const SearchData& data, Rng& rng) {
  std::vector<std::size_t> tour;
  for (std::size_t t = 1; t <= data.num_tasks(); ++t) tour.push_back(t);
  rng.shuffle(tour);
  tour.resize(3 + rng.below(5));
  return tour;
}

void check(Objective objective) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Instance inst = testing::small_instance(seed, 7, 2, 2);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 5);
    const CostEvaluator ce = testing::evaluator(objective);
    Rng rng(seed);
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<std::size_t> tour = random_tour(data, rng);
      const testing::SplitValue expected = brute_force_split(data, ce, tour);
      const auto routes = split_giant_tour(data, ce, tour);
      if (!std::isfinite(expected.first)) continue;  // no hard-feasible split: the surrogate applies
      ASSERT_TRUE(routes.has_value());
      expect_contiguous_pieces(tour, *routes, data);
      const testing::SplitValue got = value_of(data, ce, *routes);
      EXPECT_NEAR(got.first, expected.first, 1e-6 * expected.first) << "seed " << seed << " trial " << trial;
      EXPECT_NEAR(got.second, expected.second, 1e-6 * std::max(1.0, expected.second)) << "seed " << seed;
      ++compared;
    }
  }
  EXPECT_GE(compared, 30);
}

TEST(Split, MakespanIsOptimalForTheSequenceWithFleetCounts) { check(Objective::makespan); }
TEST(Split, TotalDistanceIsOptimalForTheSequenceWithFleetCounts) { check(Objective::distance); }

TEST(Split, TightCountsForceSharing) {
  // One vehicle of each type for six tasks: at most two routes, so at least one vehicle serves three or more
  // tasks in a row of the tour, and the split is still the best of those that respect the counts. Many
  // generated fleets cannot carry six tasks in two sorties; the scenarios that can are the ones compared.
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Instance inst = testing::small_instance(seed, 6, 1, 1);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 5);
    ASSERT_EQ(data.num_types(), 2u);
    const std::vector<std::size_t> tour{1, 2, 3, 4, 5, 6};
    for (Objective o : {Objective::makespan, Objective::distance}) {
      const CostEvaluator ce = testing::evaluator(o);
      const auto expected = brute_force_split(data, ce, tour);
      if (!std::isfinite(expected.first)) continue;
      const auto routes = split_giant_tour(data, ce, tour);
      ASSERT_TRUE(routes.has_value()) << "seed " << seed;
      expect_contiguous_pieces(tour, *routes, data);
      std::size_t longest = 0;
      for (const auto& r : *routes) longest = std::max(longest, r.size());
      EXPECT_GE(longest, 3u) << "seed " << seed;
      EXPECT_NEAR(value_of(data, ce, *routes).first, expected.first, 1e-6 * expected.first) << "seed " << seed;
      ++compared;
    }
  }
  EXPECT_GE(compared, 6);  // so that the test cannot pass by comparing nothing
}

TEST(Split, RouteCapsAreKeptAndTheSplitIsTheBestWithinThem) {
  // The memetic caps an offspring's routes by its first parent's (island.cpp, route_caps): the split must keep
  // the caps and be the best split that does, by the exact DP and by the priced one (label limit 0).
  int compared = 0, binding = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Instance inst = testing::small_instance(seed, 7, 3, 3);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 5);
    const CostEvaluator ce = testing::evaluator(Objective::distance);
    Rng rng(seed);
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<std::size_t> tour = random_tour(data, rng);
      const std::vector<std::size_t> caps{1 + rng.below(std::uint64_t{2}), rng.below(std::uint64_t{3})};
      const testing::SplitValue expected = brute_force_split(data, ce, tour, false, caps);
      binding += brute_force_split(data, ce, tour).first < expected.first - 1e-9;
      for (std::size_t limit : {default_exact_split_labels, std::size_t{0}}) {
        const auto routes = split_giant_tour(data, ce, tour, limit, caps);
        if (!std::isfinite(expected.first)) {
          EXPECT_FALSE(routes.has_value()) << "seed " << seed << " trial " << trial;
          continue;
        }
        if (!routes) {
          EXPECT_EQ(limit, 0u) << "seed " << seed << " trial " << trial;  // the priced split may miss
          continue;
        }
        expect_contiguous_pieces(tour, *routes, data);
        std::vector<std::size_t> used(data.num_types(), 0);
        for (std::size_t v = 0; v < routes->size(); ++v) used[data.vehicle(v).type] += !(*routes)[v].empty();
        for (std::size_t k = 0; k < caps.size(); ++k) EXPECT_LE(used[k], caps[k]) << "seed " << seed << " type " << k;
        const double got = value_of(data, ce, *routes).first;
        if (limit == 0) {
          EXPECT_GE(got, expected.first * (1 - 1e-9)) << "seed " << seed << " trial " << trial;
        } else {
          EXPECT_NEAR(got, expected.first, 1e-6 * expected.first) << "seed " << seed << " trial " << trial;
        }
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 40);
  EXPECT_GE(binding, 10);  // the caps change the best split often enough to be tested
}

// The priced split over positions (split.h), forced by a label limit of 0: it keeps the counts and is never
// better than the exact split (a bug in either would show as "better than optimal"); with counts that do
// not bind (as many vehicles per type as tasks) its first pass is the exact unlimited DP, so it is optimal.
void check_priced(Objective objective, int vehicles_per_type, bool expect_optimal) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Instance inst = testing::small_instance(seed, 7, vehicles_per_type, vehicles_per_type);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 5);
    const CostEvaluator ce = testing::evaluator(objective);
    Rng rng(seed);
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<std::size_t> tour = random_tour(data, rng);
      const testing::SplitValue expected = brute_force_split(data, ce, tour);
      if (!std::isfinite(expected.first)) continue;
      const auto routes = split_giant_tour(data, ce, tour, 0);
      if (!routes) {
        EXPECT_FALSE(expect_optimal) << "seed " << seed << " trial " << trial;
        continue;
      }
      expect_contiguous_pieces(tour, *routes, data);
      const testing::SplitValue got = value_of(data, ce, *routes);
      // Under makespan the priced bisection may miss every hard split within the counts and fall back to the
      // penalised surrogate (split.h): its routes break payload or range and are not compared.
      if (objective == Objective::makespan && !SearchSolution(data, *routes).feasible()) {
        EXPECT_FALSE(expect_optimal) << "seed " << seed << " trial " << trial;
        continue;
      }
      EXPECT_GE(got.first, expected.first * (1 - 1e-9)) << "seed " << seed << " trial " << trial;
      if (expect_optimal) {
        EXPECT_NEAR(got.first, expected.first, 1e-6 * expected.first) << "seed " << seed;
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 20);
}

TEST(Split, PricedSplitIsExactWhenCountsDoNotBind) {
  check_priced(Objective::distance, 7, true);
  check_priced(Objective::makespan, 7, true);
}
TEST(Split, PricedSplitKeepsTightCounts) {
  check_priced(Objective::distance, 2, false);
  check_priced(Objective::makespan, 2, false);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
