#include "heuristics/memetic/swap_tasks.h"

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

TEST(SwapTasks, EvaluateEqualsCostChangeOfApply) {
  testing::check_evaluate_matches_apply([](SearchSolution& s, const CostEvaluator& ce, Rng& rng) -> std::optional<double> {
    const auto [ru, i] = testing::random_task(s, rng);
    const auto [rv, j] = testing::random_task(s, rng);
    const double delta = SwapTasks{}.evaluate(s, ce, ru, i, rv, j);
    SwapTasks{}.apply(s, ru, i, rv, j);
    return delta;
  });
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
