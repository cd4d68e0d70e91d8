#include "formulation/exact/gap_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "brute_force.h"
#include "formulation/exact/exact_dp.h"

namespace rescueplan::exact {
namespace {

TEST(GapReport, ExactAndMilpRowsMeasuredAgainstTheOptimum) {
  const auto c = testing::random_case(202, 5, false);
  const GapReport r = gap_report(c.instance, c.travel, {Objective::makespan});
  ASSERT_EQ(r.rows.size(), 2u);
  ASSERT_TRUE(r.optimum.has_value());
  EXPECT_EQ(r.reference_name, "optimum");
  EXPECT_EQ(r.rows[0].method, "exact-dp");
  EXPECT_EQ(r.rows[0].status, PlanStatus::optimal);
  EXPECT_DOUBLE_EQ(r.rows[0].gap_pct, 0.0);
  EXPECT_NEAR(r.rows[1].gap_pct, 0.0, 1e-4);
  for (const LowerBound& b : r.bounds) EXPECT_LE(b.value, *r.optimum * (1 + 1e-9)) << b.name;

  const std::string csv = render_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "method,makespan_s,total_distance_m,status,gap_pct,gap_to,runtime_s,weighted_latency_s");
  const auto json = nlohmann::json::parse(render_json(r));
  EXPECT_EQ(json["rows"].size(), 2u);
  EXPECT_EQ(json["objective"], "makespan");
  EXPECT_NE(render_table(r).find("exact-dp"), std::string::npos);
}

TEST(GapReport, BeyondTheExactLimitGapsAreToTheBestLowerBound) {
  const auto c = testing::random_case(203, 6, false);
  GapOptions options{Objective::distance, {"exact"}};
  options.max_exact_tasks = 5;
  const GapReport r = gap_report(c.instance, c.travel, options);
  EXPECT_NE(r.rows[0].reason.find("skipped"), std::string::npos);
  EXPECT_FALSE(r.optimum.has_value());
  EXPECT_EQ(r.reference_name.rfind("lower bound: ", 0), 0u) << r.reference_name;
}

// Branch-and-price beside the DP: the same optimum, its bound listed; beyond the DP's limit its proof alone
// makes the reference an optimum; for the makespan its row says why it was skipped.
TEST(GapReport, BranchAndPriceRowProvesTheOptimum) {
  const auto c = testing::random_case(18, 9, false);
  const GapReport both = gap_report(c.instance, c.travel, {Objective::distance, {"exact", "bnp"}});
  ASSERT_EQ(both.rows.size(), 2u);
  EXPECT_EQ(both.rows[1].method, "branch-and-price");
  EXPECT_EQ(both.rows[1].status, PlanStatus::optimal) << both.rows[1].reason;
  EXPECT_NEAR(both.rows[1].total_distance_m, both.rows[0].total_distance_m, 1e-6 * both.rows[0].total_distance_m);
  bool listed = false;
  for (const LowerBound& b : both.bounds) listed = listed || b.name == "branch-and-price bound";
  EXPECT_TRUE(listed);

  GapOptions alone{Objective::distance, {"exact", "bnp"}};
  alone.max_exact_tasks = 5;
  const GapReport proven = gap_report(c.instance, c.travel, alone);
  ASSERT_TRUE(proven.optimum.has_value());
  EXPECT_NEAR(*proven.optimum, both.rows[0].total_distance_m, 1e-6 * both.rows[0].total_distance_m);

  const GapReport makespan = gap_report(c.instance, c.travel, {Objective::makespan, {"bnp"}});
  ASSERT_EQ(makespan.rows.size(), 1u);
  EXPECT_NE(makespan.rows[0].reason.find("skipped"), std::string::npos);
}

// The start plan `rescueplan gap` passes (its best heuristic plan) reaches branch-and-price: stopped at once,
// its row still has that plan, where without one it has none.
TEST(GapReport, BranchAndPriceStartsFromTheGivenPlan) {
  const auto c = testing::random_case(18, 9, false);
  const SolveResult dp = solve_exact_dp(c.instance, c.travel, {Objective::distance});
  ASSERT_EQ(dp.status, PlanStatus::optimal);
  GapOptions o{Objective::distance, {"bnp"}};
  o.bnp_time_limit_s = 1e-6;
  o.column_generation_time_limit_s = 0.0;
  const GapReport without = gap_report(c.instance, c.travel, o);
  ASSERT_EQ(without.rows.size(), 1u);
  EXPECT_NE(without.rows[0].status, PlanStatus::optimal);
  EXPECT_TRUE(std::isnan(without.rows[0].total_distance_m)) << without.rows[0].total_distance_m;
  o.bnp_start = &dp.assignment;
  const GapReport with = gap_report(c.instance, c.travel, o);
  ASSERT_EQ(with.rows.size(), 1u);
  EXPECT_NEAR(with.rows[0].total_distance_m, dp.cost.total_distance_m, 1e-9 * dp.cost.total_distance_m);
}

TEST(GapReport, RejectsUnknownMethods) {
  GapOptions options;
  options.methods = {"exact", "magic"};
  EXPECT_NE(options.invalid_reason().find("magic"), std::string::npos);
}

}  // namespace
}  // namespace rescueplan::exact
