// The memetic solver's islands (islands > 1): the same plan for a seed and a number of islands, the
// offspring budget shared out exactly, the stall checked where the islands meet, and a migrant that
// becomes the receiving island's best.

#include <cstdint>

#include <gtest/gtest.h>

#include "formulation/assignment.h"
#include "heuristics/memetic/island.h"
#include "heuristics/memetic/memetic.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

MemeticOptions islands(Objective objective, int count, std::int64_t offspring) {
  MemeticOptions o = testing::after_offspring(objective, offspring);
  o.islands = count;
  o.migration_interval = 30;
  return o;
}

TEST(MemeticIslands, SameSeedAndIslandCountSameResult) {
  const Instance inst = testing::small_instance(12, 18, 3, 2);
  const TravelMatrices tm = testing::euclidean(inst);
  for (int count : {2, 3})
    for (Objective objective : {Objective::makespan, Objective::distance}) {
      Rng a(9), b(9);
      const MemeticResult ra = run_memetic(inst, tm, islands(objective, count, 200), a);
      const MemeticResult rb = run_memetic(inst, tm, islands(objective, count, 200), b);
      EXPECT_EQ(ra.result.assignment.routes, rb.result.assignment.routes) << count << " islands";
      EXPECT_EQ(ra.result.cost.makespan_s, rb.result.cost.makespan_s);
      EXPECT_EQ(ra.result.cost.total_distance_m, rb.result.cost.total_distance_m);
      EXPECT_EQ(ra.restarts, rb.restarts);
      EXPECT_EQ(a.next(), b.next());  // the caller's generator advanced alike
      ASSERT_EQ(ra.result.status, PlanStatus::feasible) << ra.result.reason;
      EXPECT_TRUE(assignment_cost(inst, tm, ra.result.assignment).feasible);
      const MethodValue* recorded = find_method(ra.result.method, "memetic.islands");
      ASSERT_NE(recorded, nullptr);
      EXPECT_EQ(std::get<std::int64_t>(*recorded), count);
    }
}

TEST(MemeticIslands, SameSeedSameResultUnderTheMissionModel) {
  // Each island keeps its own mission scorer and score cache; shared, the threads would race on them.
  const auto missions = testing::small_missions(3, 9, 6);
  EXPECT_EQ(missions.size(), 3u);
  for (const auto& [seed, inst] : missions) {
    const TravelMatrices tm = testing::euclidean(inst);
    Rng a(seed), b(seed);
    const SolveResult ra = solve_memetic(inst, tm, islands(Objective::latency, 2, 120), a);
    const SolveResult rb = solve_memetic(inst, tm, islands(Objective::latency, 2, 120), b);
    EXPECT_EQ(ra.assignment.routes, rb.assignment.routes) << "seed " << seed;
    EXPECT_EQ(ra.cost.weighted_latency_s, rb.cost.weighted_latency_s);
  }
}

TEST(MemeticIslands, OffspringBudgetIsSharedExactly) {
  const Instance inst = testing::small_instance(3, 14, 3, 2);
  const TravelMatrices tm = testing::euclidean(inst);
  for (std::int64_t budget : {1, 2, 301}) {
    Rng rng(4);
    const MemeticResult r = run_memetic(inst, tm, islands(Objective::distance, 3, budget), rng);
    EXPECT_EQ(r.iterations, budget);
    EXPECT_EQ(r.stop_reason, "max_iterations");
    ASSERT_FALSE(r.curve.empty());
    for (std::size_t k = 1; k < r.curve.size(); ++k) {
      EXPECT_GE(r.curve[k].time_s, r.curve[k - 1].time_s);
      EXPECT_LE(r.curve[k].total_distance_m, r.curve[k - 1].total_distance_m);  // each point improves
    }
    EXPECT_DOUBLE_EQ(r.curve.back().total_distance_m, r.result.cost.total_distance_m);
  }
}

TEST(MemeticIslands, StallIsCheckedWhereTheIslandsMeet) {
  const Instance inst = testing::small_instance(5, 10, 2, 1);
  const TravelMatrices tm = testing::euclidean(inst);
  MemeticOptions o = islands(Objective::makespan, 2, 0);
  o.max_iterations_no_improvement = 100;
  o.migration_interval = 25;
  Rng rng(2);
  const MemeticResult r = run_memetic(inst, tm, o, rng);
  EXPECT_EQ(r.stop_reason, "no_improvement");
  // Whole rounds of 2 x 25 offspring, at least the last two without improvement.
  EXPECT_EQ(r.iterations % 50, 0);
  EXPECT_GE(r.iterations, 100);
  EXPECT_EQ(r.result.status, PlanStatus::feasible);
}

TEST(MemeticIslands, AMigrantBecomesTheReceiversBest) {
  const Instance inst = testing::small_instance(8, 40, 10, 5);
  const TravelMatrices tm = testing::euclidean(inst);
  const SearchData data(inst, tm, 10);
  MemeticOptions o = islands(Objective::distance, 1, 0);
  const auto start = Island::Clock::now();
  Rng ra(1), rb(2);
  Island strong(data, o, ra, start), weak(data, o, rb, start);
  ASSERT_EQ(strong.evolve(Termination::after_iterations(300)), "max_iterations");
  ASSERT_EQ(weak.evolve(Termination::after_iterations(1)), "max_iterations");
  ASSERT_TRUE(strong.best() && weak.best());
  ASSERT_LT(strong.best_cost(), weak.best_cost());  // three hundred offspring against one
  const std::size_t improvements = weak.improvements().size();
  weak.receive(*strong.best());
  EXPECT_DOUBLE_EQ(weak.best_cost(), strong.best_cost());
  EXPECT_EQ(weak.improvements().size(), improvements);  // an arrival, not an improvement of its own
  // The island goes on from where it stopped, with the migrant among its parents.
  EXPECT_EQ(weak.evolve(Termination::after_iterations(50)), "max_iterations");
  EXPECT_EQ(weak.iterations(), 50);
  EXPECT_LE(weak.best_cost(), strong.best_cost());
}

TEST(MemeticIslands, InvalidIslandCountsThrow) {
  const Instance inst = testing::small_instance(1, 5, 2, 1);
  const TravelMatrices tm = testing::euclidean(inst);
  for (int count : {0, -1, 65}) {
    MemeticOptions o = islands(Objective::makespan, count, 10);
    EXPECT_FALSE(o.invalid_reason().empty());
    Rng rng(1);
    EXPECT_THROW(solve_memetic(inst, tm, o, rng), std::invalid_argument);
  }
  MemeticOptions o = islands(Objective::makespan, 2, 10);
  o.migration_interval = 0;
  EXPECT_FALSE(o.invalid_reason().empty());
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
