#include "heuristics/memetic/resequence_route.h"

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

TEST(ResequenceRoute, EvaluateEqualsCostChangeOfApplyAndNeverWorsens) {
  testing::check_evaluate_matches_apply([](SearchSolution& s, const CostEvaluator& ce, Rng& rng) -> std::optional<double> {
    const std::size_t r = rng.below(std::uint64_t{s.num_routes()});
    const double delta = ResequenceRoute{}.evaluate(s, ce, r);
    EXPECT_LE(delta, 1e-9);
    ResequenceRoute{}.apply(s, r);
    return delta;
  });
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
