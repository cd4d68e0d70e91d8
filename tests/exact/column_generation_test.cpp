#include "formulation/exact/column_generation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "brute_force.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/gap_report.h"
#include "formulation/exact/lower_bounds.h"
#include "formulation/benchmark_io.h"
#include "formulation/load_instance.h"

namespace rescueplan::exact {
namespace {

double bound_named(const LowerBoundReport& r, const std::string& prefix) {
  for (const LowerBound& b : r.bounds)
    if (b.name.rfind(prefix, 0) == 0) return b.value;
  throw std::runtime_error("no bound named " + prefix);
}

// Elementary pricing: every task in every neighbourhood (the fixtures have at most 9 tasks).
ColumnGenerationOptions elementary() {
  ColumnGenerationOptions o;
  o.ng_size = 32;
  o.time_limit_s = 60.0;
  return o;
}

// 120 random scenarios (plain, perturbed ground matrices with unreachable pairs, and the mission model with
// deadlines and sorties): the bound never exceeds the DP optimum, dominates the bounds it extends, and lifts
// above them often enough that the comparison means something.
TEST(ColumnGeneration, NeverExceedsTheOptimumAndDominatesTheBoundsItExtends) {
  int compared = 0, above_assignment = 0, above_round_trip = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const std::size_t tasks = 3 + seed % 6;
    const auto c = seed % 3 == 2 ? testing::random_mission_case(seed, tasks, seed % 2 == 0)
                                 : testing::random_case(seed, tasks, seed % 3 == 1);
    for (Objective o : {Objective::distance, Objective::makespan}) {
      const SolveResult dp = solve_exact_dp(c.instance, c.travel, {o});
      const LowerBoundReport cheap = lower_bounds(c.instance, c.travel, {o});
      ColumnGenerationResult cg;
      if (o == Objective::distance) {
        cg = column_generation_distance_bound(c.instance, c.travel, elementary());
      } else {
        cg = column_generation_makespan_bound(c.instance, c.travel, elementary(), bound_named(cheap, "round-trip"),
                                              std::numeric_limits<double>::infinity());
      }
      ASSERT_GT(cg.bound, -std::numeric_limits<double>::infinity()) << c.instance.name();
      if (dp.status != PlanStatus::optimal) {
        EXPECT_TRUE(dp.status == PlanStatus::infeasible) << c.instance.name();
        continue;
      }
      ++compared;
      const double optimum = o == Objective::distance ? dp.cost.total_distance_m : dp.cost.makespan_s;
      EXPECT_LE(cg.bound, optimum * (1 + 1e-9)) << c.instance.name() << " " << to_string(o);
      // Elementary routes: the LP the Ipopt set-partitioning bound approaches from below.
      const double sp = bound_named(cheap, "set-partitioning");
      EXPECT_GE(cg.bound, sp - 1e-6 * optimum) << c.instance.name() << " " << to_string(o);
      if (o == Objective::distance) {
        EXPECT_TRUE(cg.converged) << c.instance.name();
        const double assignment = bound_named(cheap, "assignment");
        above_assignment += cg.bound > assignment * (1 + 1e-6);
      } else {
        const double round_trip = bound_named(cheap, "round-trip");
        EXPECT_GE(cg.bound, round_trip) << c.instance.name();
        above_round_trip += cg.bound > round_trip * (1 + 1e-6);
      }
    }
  }
  EXPECT_GT(compared, 150);
  EXPECT_GT(above_assignment, 20);
  EXPECT_GT(above_round_trip, 10);
}

// The latency bound (routes timed from 0) on 120 random scenarios, most with the mission model (priorities,
// deadlines, sorties, turnarounds): never above the DP's latency optimum, at least the earliest-arrival bound
// it dominates in theory (each route reaches each task no sooner than the fastest direct trip), and above the
// best other latency bound often enough that it adds something.
TEST(ColumnGeneration, LatencyBoundNeverExceedsTheOptimum) {
  int compared = 0, above_others = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const std::size_t tasks = 3 + seed % 6;
    const auto c = seed % 3 == 0 ? testing::random_case(seed, tasks, seed % 2 == 1)
                                 : testing::random_mission_case(seed, tasks, seed % 2 == 0);
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {Objective::latency});
    const ColumnGenerationResult cg = column_generation_latency_bound(c.instance, c.travel, elementary());
    ASSERT_GT(cg.bound, -std::numeric_limits<double>::infinity()) << c.instance.name();
    if (dp.status != PlanStatus::optimal) continue;
    ++compared;
    const double optimum = dp.cost.weighted_latency_s;
    EXPECT_TRUE(cg.converged) << c.instance.name();
    EXPECT_LE(cg.bound, optimum * (1 + 1e-9)) << c.instance.name() << ": " << cg.summary();
    const LowerBoundReport cheap = lower_bounds(c.instance, c.travel, {Objective::latency});
    EXPECT_GE(cg.bound, bound_named(cheap, "earliest arrival") - 1e-6 * optimum) << c.instance.name();
    above_others += cg.bound > cheap.best.value * (1 + 1e-6);
  }
  EXPECT_GT(compared, 60);
  EXPECT_GT(above_others, 20);
}

// With every elementary route enumerated, CLP solves the same master at once: column generation must reach
// its optimum, neither less (it stopped early) nor more (its bound would be invalid).
TEST(ColumnGeneration, EqualsTheEnumeratedMasterOnTinyInstances) {
  int compared = 0;
  for (std::uint64_t seed = 500; seed < 540; ++seed) {
    const auto c = testing::random_case(seed, 3 + seed % 5, false);
    const double enumerated = enumerated_master_lp(c.instance, c.travel);
    const ColumnGenerationResult cg = column_generation_distance_bound(c.instance, c.travel, elementary());
    if (!std::isfinite(enumerated)) continue;
    ++compared;
    EXPECT_TRUE(cg.converged) << c.instance.name() << ": " << cg.summary();
    EXPECT_NEAR(cg.bound, enumerated, 1e-6 * enumerated) << c.instance.name();
    EXPECT_NEAR(cg.lp_value, enumerated, 1e-6 * enumerated) << c.instance.name();
  }
  EXPECT_GE(compared, 25);
}

// Smaller ng-neighbourhoods price a larger route set: the bound can only drop, and the heuristic pricing
// changes the path, never the converged value.
TEST(ColumnGeneration, NgRelaxationAndHeuristicPricingKeepTheBoundOrdered) {
  for (std::uint64_t seed = 600; seed < 620; ++seed) {
    const auto c = testing::random_case(seed, 8, seed % 2 == 0);
    ColumnGenerationOptions ng3 = elementary(), exact_only = elementary();
    ng3.ng_size = 3;
    exact_only.heuristic_pricing = false;
    const double full = column_generation_distance_bound(c.instance, c.travel, elementary()).bound;
    EXPECT_LE(column_generation_distance_bound(c.instance, c.travel, ng3).bound, full * (1 + 1e-6)) << seed;
    EXPECT_NEAR(column_generation_distance_bound(c.instance, c.travel, exact_only).bound, full, 1e-6 * full) << seed;
  }
}

// Neighbourhoods grown where the LP cycles (from ng-2) lift the bound over ng-2's, never above the elementary
// routes' bound (the grown neighbourhoods still relax them), and lift it on many seeds; with the cap at the
// starting size nothing grows.
TEST(ColumnGeneration, GrownNeighbourhoodsLiftTheBoundTowardTheElementaryOne) {
  int lifted = 0;
  for (std::uint64_t seed = 800; seed < 840; ++seed) {
    const auto c = testing::random_case(seed, 8, seed % 2 == 0);
    ColumnGenerationOptions fixed = elementary(), grown = elementary();
    fixed.ng_size = grown.ng_size = 2;
    fixed.ng_max_size = 2;
    grown.ng_max_size = 16;
    const double full = column_generation_distance_bound(c.instance, c.travel, elementary()).bound;
    const ColumnGenerationResult a = column_generation_distance_bound(c.instance, c.travel, fixed);
    const ColumnGenerationResult b = column_generation_distance_bound(c.instance, c.travel, grown);
    ASSERT_TRUE(a.converged && b.converged) << seed;
    EXPECT_EQ(a.ng_growths, 0u);
    EXPECT_GE(b.bound, a.bound - 1e-6 * std::abs(full)) << seed << ": " << b.summary();
    EXPECT_LE(b.bound, full * (1 + 1e-6)) << seed << ": " << b.summary();
    lifted += b.bound > a.bound + 1e-6 * std::abs(full);
  }
  EXPECT_GT(lifted, 10);
}

// Exact pricing cut by its label limit in every round still bounds the least reduced cost (the open labels'
// completion bounds): the value is finite, never above the converged bound, nor above the DP optimum.
// (Those completion bounds ignore every resource, so such a value is weak: validity is what is checked.)
TEST(ColumnGeneration, PricingCutByTheLabelLimitStillGivesAValidBound) {
  int cut_runs = 0;
  for (std::uint64_t seed = 700; seed < 730; ++seed) {
    const auto c = testing::random_case(seed, 8, seed % 2 == 0);
    ColumnGenerationOptions few = elementary();
    few.max_labels = 150;
    few.heuristic_pricing = false;
    const ColumnGenerationResult full = column_generation_distance_bound(c.instance, c.travel, elementary());
    const ColumnGenerationResult cut = column_generation_distance_bound(c.instance, c.travel, few);
    cut_runs += !cut.converged;
    EXPECT_LE(cut.bound, full.bound * (1 + 1e-9)) << seed << ": " << cut.summary();
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {Objective::distance});
    if (dp.status == PlanStatus::optimal) {
      EXPECT_LE(cut.bound, dp.cost.total_distance_m * (1 + 1e-9)) << seed;
    }
    EXPECT_TRUE(std::isfinite(cut.bound)) << seed;
  }
  EXPECT_GT(cut_runs, 5);  // the limit did cut
}

TEST(ColumnGeneration, ATaskNoVehicleCanReachProvesInfeasibility) {
  auto c = testing::random_case(7, 5, false);
  TravelMatrices cut = c.travel;
  for (std::size_t i = 0; i < cut.air.size(); ++i)
    if (i != 3) cut.air(i, 3) = cut.air(3, i) = cut.ground(i, 3) = cut.ground(3, i) = DistanceMatrix::unreachable;
  const Instance& heavy = c.instance;
  c.travel = cut;
  EXPECT_EQ(column_generation_distance_bound(heavy, c.travel, {}).bound, std::numeric_limits<double>::infinity());
  EXPECT_EQ(column_generation_makespan_bound(heavy, c.travel, {}, 0.0, std::numeric_limits<double>::infinity()).bound,
            std::numeric_limits<double>::infinity());
}

TEST(ColumnGeneration, RejectsBadOptions) {
  ColumnGenerationOptions o;
  o.ng_size = 0;
  EXPECT_NE(o.invalid_reason().find("ng_size"), std::string::npos);
  o = {};
  o.time_limit_s = 0.0;
  EXPECT_NE(o.invalid_reason().find("time limit"), std::string::npos);
}

// On 30 tasks (beyond the DP and the route table) the bound is finite, and a run cut short by its time limit
// returns a value no larger than the converged one (each round's Lagrangian value is below the LP optimum),
// or nothing at all.
TEST(ColumnGeneration, PaperThirtyDistanceBoundAndItsTimeLimit) {
  const Instance instance = load_instance(std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/paper-30.json");
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  ColumnGenerationOptions o;
  o.time_limit_s = 60.0;
  const ColumnGenerationResult full = column_generation_distance_bound(instance, travel, o);
  ASSERT_TRUE(std::isfinite(full.bound)) << full.summary();
  const LowerBoundReport cheap = lower_bounds(instance, travel, {Objective::distance});
  EXPECT_GE(full.bound, bound_named(cheap, "assignment")) << full.summary();
  o.time_limit_s = 0.05;
  const ColumnGenerationResult cut = column_generation_distance_bound(instance, travel, o);
  EXPECT_LE(cut.bound, full.bound * (1 + 1e-9)) << cut.summary();
}

// Published CVRPLIB optima (the file's fleet, rounded distances, unlimited range): the root bound stays below
// each, and within 5 % of it (ng-routes are weaker than elementary ones, never stronger).
TEST(ColumnGeneration, StaysBelowPublishedCvrpOptima) {
  for (const auto& [file, vehicles, optimum] : {std::tuple{"E-n13-k4", 4, 247.0}, std::tuple{"P-n16-k8", 8, 450.0},
                                                 std::tuple{"E-n22-k4", 4, 375.0}, std::tuple{"P-n22-k8", 8, 603.0}}) {
    const Instance instance = read_benchmark(std::string(RESCUEPLAN_TEST_DATA_DIR) + "/benchmarks/cvrp/" + file + ".vrp",
                                             {vehicles, EuclideanRule::rounded});
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    ColumnGenerationOptions o;
    o.time_limit_s = 60.0;
    const ColumnGenerationResult r = column_generation_distance_bound(instance, travel, o);
    EXPECT_TRUE(r.converged) << file << ": " << r.summary();
    EXPECT_LE(r.bound, optimum) << file;
    EXPECT_GT(r.bound, 0.95 * optimum) << file << ": " << r.summary();
  }
}

TEST(ColumnGeneration, GapReportListsTheBound) {
  const auto c = testing::random_case(11, 6, false);
  GapOptions options;
  options.objective = Objective::distance;
  options.methods = {"exact"};
  const GapReport report = gap_report(c.instance, c.travel, options);
  bool listed = false;
  for (const LowerBound& b : report.bounds) listed = listed || b.name == "column-generation";
  EXPECT_TRUE(listed);
  options.column_generation_time_limit_s = 0.0;
  for (const LowerBound& b : gap_report(c.instance, c.travel, options).bounds) EXPECT_NE(b.name, "column-generation");
}

}  // namespace
}  // namespace rescueplan::exact
