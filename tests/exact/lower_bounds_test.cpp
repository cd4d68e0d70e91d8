#include "formulation/exact/lower_bounds.h"

#include <gtest/gtest.h>

#include "brute_force.h"
#include "formulation/exact/exact_dp.h"

namespace rescueplan::exact {
namespace {

TEST(LowerBounds, NeverExceedTheOptimum) {
  int compared = 0;
  for (std::uint64_t seed = 300; seed < 330; ++seed) {
    const auto c = testing::random_case(seed, 4 + seed % 5, seed % 3 == 0);
    for (Objective o : {Objective::makespan, Objective::distance}) {
      const SolveResult dp = solve_exact_dp(c.instance, c.travel, {o});
      const LowerBoundReport report = lower_bounds(c.instance, c.travel, {o});
      ASSERT_FALSE(report.bounds.empty());
      if (dp.status != PlanStatus::optimal) continue;
      ++compared;
      const double optimum = o == Objective::makespan ? dp.cost.makespan_s : dp.cost.total_distance_m;
      for (const LowerBound& b : report.bounds)
        EXPECT_LE(b.value, optimum) << c.instance.name() << " " << to_string(o) << " " << b.name;
      EXPECT_GE(report.best.value, report.bounds.front().value);
      // The set-partitioning LP bound (last) is a real number, and at least as strong as the cheap ones here.
      EXPECT_TRUE(std::isfinite(report.bounds.back().value)) << c.instance.name() << " " << to_string(o);
      EXPECT_GE(report.bounds.back().value, report.bounds.front().value - 1e-6 * optimum) << c.instance.name();
      // Knowing the optimum must not lift the bound past it either.
      LowerBoundOptions told{o};
      told.upper_bound = optimum;
      EXPECT_LE(lower_bounds(c.instance, c.travel, told).best.value, optimum) << c.instance.name();
    }
  }
  EXPECT_GT(compared, 20);
}

TEST(LowerBounds, SetPartitioningBoundIsOnlyForEnumerableSizes) {
  const auto c = testing::random_case(9, 6, false);
  LowerBoundOptions options{Objective::distance};
  options.max_enumerated_tasks = 5;
  EXPECT_EQ(lower_bounds(c.instance, c.travel, options).bounds.size(), 1u);
  options.max_enumerated_tasks = 6;
  EXPECT_EQ(lower_bounds(c.instance, c.travel, options).bounds.size(), 2u);
}

}  // namespace
}  // namespace rescueplan::exact
