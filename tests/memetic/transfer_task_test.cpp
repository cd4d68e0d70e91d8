#include "heuristics/memetic/transfer_task.h"

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

// A task handed to a route of the other kind (UGV to UAV or back) at its cheapest position.
TEST(TransferTask, EvaluateEqualsCostChangeOfApplyAcrossKinds) {
  testing::check_evaluate_matches_apply([](SearchSolution& s, const CostEvaluator& ce, Rng& rng) -> std::optional<double> {
    const auto [ru, i] = testing::random_task(s, rng);
    std::vector<std::size_t> other;
    for (std::size_t r = 0; r < s.num_routes(); ++r)
      if (s.route(r).profile->type != s.route(ru).profile->type) other.push_back(r);
    if (other.empty()) return std::nullopt;
    const std::size_t rv = other[rng.below(std::uint64_t{other.size()})];
    const double delta = TransferTask{}.evaluate(s, ce, ru, i, rv);
    TransferTask{}.apply(s, ru, i, rv);
    return delta;
  });
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
