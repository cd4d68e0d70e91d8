#include "heuristics/memetic/relocate.h"

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

TEST(Relocate, EvaluateEqualsCostChangeOfApply) {
  testing::check_evaluate_matches_apply([](SearchSolution& s, const CostEvaluator& ce, Rng& rng) -> std::optional<double> {
    const auto [ru, i] = testing::random_task(s, rng);
    const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
    const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
    const double delta = Relocate{}.evaluate(s, ce, ru, i, rv, j);
    Relocate{}.apply(s, ru, i, rv, j);
    return delta;
  });
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
