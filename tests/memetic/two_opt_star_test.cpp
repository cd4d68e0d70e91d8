#include "heuristics/memetic/two_opt_star.h"

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

// Tails moved between a UAV and a UGV are measured by the receiving kind's matrix.
TEST(TwoOptStar, EvaluateEqualsCostChangeOfApply) {
  testing::check_evaluate_matches_apply([](SearchSolution& s, const CostEvaluator& ce, Rng& rng) -> std::optional<double> {
    const std::size_t ru = rng.below(std::uint64_t{s.num_routes()});
    const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
    if (ru == rv) return std::nullopt;
    const std::size_t i = rng.below(std::uint64_t{s.route(ru).size() + 1});
    const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
    const double delta = TwoOptStar{}.evaluate(s, ce, ru, i, rv, j);
    TwoOptStar{}.apply(s, ru, i, rv, j);
    return delta;
  });
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
