#include "heuristics/memetic/two_opt_star.h"

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

// Every position pair of random routes, across the two kinds: tails moved between a UAV and a UGV are
// measured by the receiving kind's matrix.
void expect_evaluate_matches_apply(bool reversed) {
  testing::check_evaluate_matches_apply([reversed](SearchSolution& s, const CostEvaluator& ce, Rng& rng) -> std::optional<double> {
    const std::size_t ru = rng.below(std::uint64_t{s.num_routes()});
    const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
    if (ru == rv) return std::nullopt;
    const std::size_t i = rng.below(std::uint64_t{s.route(ru).size() + 1});
    const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
    const TwoOptStar move;
    const double delta = reversed ? move.evaluate_reversed(s, ce, ru, i, rv, j) : move.evaluate(s, ce, ru, i, rv, j);
    if (reversed) {
      move.apply_reversed(s, ru, i, rv, j);
    } else {
      move.apply(s, ru, i, rv, j);
    }
    return delta;
  });
}

TEST(TwoOptStar, EvaluateEqualsCostChangeOfApply) { expect_evaluate_matches_apply(false); }

TEST(TwoOptStar, ReversedEvaluateEqualsCostChangeOfApply) { expect_evaluate_matches_apply(true); }

// Two routes of four tasks on a small instance; the moves below join u = 2 (route 0, position 2) and
// v = 7 (route 1, position 3).
class TwoRoutes : public ::testing::Test {
 protected:
  const Instance inst = testing::small_instance(3, 8, 3, 2);
  const TravelMatrices tm = testing::euclidean(inst);
  const SearchData data{inst, tm, 4};
  SearchSolution s{data, {{1, 2, 3, 4}, {5, 6, 7, 8}, {}, {}, {}}};
};

// The tails exchanged: route ru ends ..., u, v's successors, and route rv ..., v, u's successors.
TEST_F(TwoRoutes, TailExchange) {
  TwoOptStar{}.apply(s, 0, 2, 1, 3);
  EXPECT_EQ(s.tasks_of(0), (std::vector<std::size_t>{1, 2, 8}));
  EXPECT_EQ(s.tasks_of(1), (std::vector<std::size_t>{5, 6, 7, 3, 4}));
}

// The reversed form joins u to v: route ru ends ..., u, v, v's predecessors, and route rv starts with ru's
// last task.
TEST_F(TwoRoutes, ReversedJoinsTheTwoTasksAndReversesBothHalves) {
  TwoOptStar{}.apply_reversed(s, 0, 2, 1, 3);
  EXPECT_EQ(s.tasks_of(0), (std::vector<std::size_t>{1, 2, 7, 6, 5}));
  EXPECT_EQ(s.tasks_of(1), (std::vector<std::size_t>{4, 3, 8}));
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
