#include "heuristics/memetic/or_opt.h"

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

TEST(OrOpt, EvaluateEqualsCostChangeOfApply) {
  testing::check_evaluate_matches_apply([](SearchSolution& s, const CostEvaluator& ce, Rng& rng) -> std::optional<double> {
    const auto [ru, i] = testing::random_task(s, rng);
    const std::size_t length = 1 + rng.below(std::uint64_t{3});
    const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
    const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
    const bool reversed = rng.bernoulli(0.5);
    if (!OrOpt::valid(s, ru, i, length, rv, j)) return std::nullopt;
    const double delta = OrOpt{}.evaluate(s, ce, ru, i, length, rv, j, reversed);
    OrOpt{}.apply(s, ru, i, length, rv, j, reversed);
    return delta;
  });
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
