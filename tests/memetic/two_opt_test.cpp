#include "heuristics/memetic/two_opt.h"

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

TEST(TwoOpt, EvaluateEqualsCostChangeOfApply) {
  testing::check_evaluate_matches_apply([](SearchSolution& s, const CostEvaluator& ce, Rng& rng) -> std::optional<double> {
    const auto [r, a] = testing::random_task(s, rng);
    const std::size_t b = 1 + rng.below(std::uint64_t{s.route(r).size()});
    if (a == b) return std::nullopt;
    const std::size_t i = std::min(a, b), j = std::max(a, b);
    const double delta = TwoOpt{}.evaluate(s, ce, r, i, j);
    TwoOpt{}.apply(s, r, i, j);
    return delta;
  });
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
