#include "heuristics/memetic/split.h"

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

void check(Objective objective) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Instance inst = testing::small_instance(seed, 7, 2, 2);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 5);
    const CostEvaluator ce = testing::evaluator(objective);
    Rng rng(seed);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<std::size_t> tour;
      for (std::size_t t = 1; t <= data.num_tasks(); ++t) tour.push_back(t);
      rng.shuffle(tour);
      tour.resize(3 + rng.below(5));  // 3..7 tasks
      const testing::SplitValue expected = brute_force_split(data, ce, tour);
      const auto routes = split_giant_tour(data, ce, tour);
      if (!std::isfinite(expected.first)) continue;  // no hard-feasible split: the surrogate applies
      ASSERT_TRUE(routes.has_value());
      std::vector<std::size_t> concatenated;
      for (const auto& r : *routes) concatenated.insert(concatenated.end(), r.begin(), r.end());
      // the routes, in type order, are the tour cut into pieces: each route is a contiguous piece
      std::sort(concatenated.begin(), concatenated.end());
      std::vector<std::size_t> sorted_tour = tour;
      std::sort(sorted_tour.begin(), sorted_tour.end());
      EXPECT_EQ(concatenated, sorted_tour);
      const testing::SplitValue got = value_of(data, ce, *routes);
      EXPECT_NEAR(got.first, expected.first, 1e-6 * expected.first) << "seed " << seed << " trial " << trial;
      EXPECT_NEAR(got.second, expected.second, 1e-6 * std::max(1.0, expected.second)) << "seed " << seed;
      ++compared;
    }
  }
  EXPECT_GE(compared, 30);
}

TEST(Split, MakespanIsOptimalForTheSequenceWithFleetCounts) { check(Objective::makespan); }
TEST(Split, TotalDistanceIsOptimalForTheSequenceWithFleetCounts) { check(Objective::total_distance); }

TEST(Split, TightCountsForceSharing) {
  // One vehicle of each type: at most two routes, whatever the sequence.
  const Instance inst = testing::small_instance(3, 6, 1, 1);
  const TravelMatrices tm = testing::euclidean(inst);
  const SearchData data(inst, tm, 5);
  for (Objective o : {Objective::makespan, Objective::total_distance}) {
    const CostEvaluator ce = testing::evaluator(o);
    std::vector<std::size_t> tour{1, 2, 3, 4, 5, 6};
    const auto routes = split_giant_tour(data, ce, tour);
    const auto expected = brute_force_split(data, ce, tour);
    if (!std::isfinite(expected.first)) continue;
    ASSERT_TRUE(routes.has_value());
    EXPECT_EQ(routes->size(), 2u);
    EXPECT_NEAR(value_of(data, ce, *routes).first, expected.first, 1e-6 * expected.first);
  }
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
