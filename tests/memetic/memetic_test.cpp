#include "heuristics/memetic/memetic.h"

#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

MemeticOptions iterations(Objective objective, std::int64_t n) { return testing::after_offspring(objective, n); }

TEST(Memetic, ResultIsFeasibleAndRecordsItsOptions) {
  const Instance inst = testing::small_instance(11, 15, 3, 2);
  const TravelMatrices tm = testing::euclidean(inst);
  for (Objective objective : {Objective::makespan, Objective::distance}) {
    Rng rng(5);
    const MemeticResult r = run_memetic(inst, tm, iterations(objective, 300), rng);
    EXPECT_EQ(r.result.status, PlanStatus::feasible) << r.result.reason;
    const AssignmentCost cost = assignment_cost(inst, tm, r.result.assignment);
    EXPECT_TRUE(cost.feasible) << cost.reason;
    EXPECT_DOUBLE_EQ(cost.makespan_s, r.result.cost.makespan_s);
    EXPECT_EQ(r.stop_reason, "max_iterations");
    ASSERT_FALSE(r.curve.empty());
    for (std::size_t k = 1; k < r.curve.size(); ++k) EXPECT_GE(r.curve[k].iteration, r.curve[k - 1].iteration);
    const MethodValue* alloc = find_method(r.result.method, "allocation");
    ASSERT_NE(alloc, nullptr);
    EXPECT_EQ(std::get<std::string>(*alloc), "memetic");
    EXPECT_NE(find_method(r.result.method, "memetic.restart_after"), nullptr);
    EXPECT_NE(find_method(r.result.method, "memetic.swap_star"), nullptr);
    EXPECT_NE(find_method(r.result.method, "seed"), nullptr);
  }
}

TEST(Memetic, SameSeedSameResult) {
  const Instance inst = testing::small_instance(12, 14, 3, 2);
  const TravelMatrices tm = testing::euclidean(inst);
  for (Objective objective : {Objective::makespan, Objective::distance}) {
    Rng a(9), b(9);
    const SolveResult ra = solve_memetic(inst, tm, iterations(objective, 200), a);
    const SolveResult rb = solve_memetic(inst, tm, iterations(objective, 200), b);
    EXPECT_EQ(ra.assignment.routes, rb.assignment.routes);
    EXPECT_EQ(ra.cost.makespan_s, rb.cost.makespan_s);
    EXPECT_EQ(ra.cost.total_distance_m, rb.cost.total_distance_m);
  }
}

// A limit already passed when the search starts still gives a plan: the first individual is made whatever
// the clock says. A replan that solves its remaining problem again late gets milliseconds, and the memetic
// once returned no routes there ("no giant tour could be split"), with one island and with three, under the
// paper model and the mission model.
TEST(Memetic, ALimitAlreadyPassedStillGivesAPlan) {
  const Instance paper = testing::small_instance(11, 15, 3, 2);
  const std::optional<Instance> mission = testing::small_mission(3, 9);
  ASSERT_TRUE(mission.has_value());
  for (const Instance* inst : {&paper, &*mission}) {
    const TravelMatrices tm = testing::euclidean(*inst);
    for (int islands : {1, 3}) {
      MemeticOptions o;
      o.objective = inst == &paper ? Objective::makespan : Objective::latency;
      o.time_limit_s = 1e-9;
      o.islands = islands;
      Rng rng(5);
      const MemeticResult r = run_memetic(*inst, tm, o, rng);
      EXPECT_EQ(r.stop_reason, "time_limit") << inst->name();
      std::size_t served = 0;
      for (const auto& route : r.result.assignment.routes) served += route.size();
      EXPECT_EQ(served, inst->num_tasks()) << inst->name() << " with " << islands << " islands: " << r.result.reason;
    }
  }
}

TEST(Memetic, InvalidOptionsThrow) {
  const Instance inst = testing::small_instance(1, 5, 2, 1);
  const TravelMatrices tm = testing::euclidean(inst);
  MemeticOptions o;
  o.min_population = 1;
  EXPECT_FALSE(o.invalid_reason().empty());
  Rng rng(1);
  EXPECT_THROW(solve_memetic(inst, tm, o, rng), std::invalid_argument);
  MemeticOptions none;
  none.time_limit_s = 0.0;
  EXPECT_FALSE(none.invalid_reason().empty());
}

// Brute force over every order of the tasks, every cut and every type per route (with counts): every
// assignment is some cut sequence, so this is the optimum.
double brute_force_optimum(const Instance& inst, const TravelMatrices& tm, Objective objective) {
  const SearchData data(inst, tm, 5);
  const CostEvaluator ce = testing::evaluator(objective);
  std::vector<std::size_t> tour(inst.num_tasks());
  std::iota(tour.begin(), tour.end(), std::size_t{1});
  double best = std::numeric_limits<double>::infinity();
  do best = std::min(best, testing::brute_force_split(data, ce, tour, true).first);
  while (std::next_permutation(tour.begin(), tour.end()));
  return best;
}

TEST(Memetic, FindsTheBruteForceOptimumOnTinyInstances) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Instance inst = testing::small_instance(seed, 5 + static_cast<int>(seed % 2), 2, 1);
    const TravelMatrices tm = testing::euclidean(inst);
    for (Objective objective : {Objective::makespan, Objective::distance}) {
      const double optimum = brute_force_optimum(inst, tm, objective);
      for (int islands : {1, 2})
        for (bool swap_star : {true, false}) {
          Rng rng(seed);
          MemeticOptions o = iterations(objective, 200);
          o.swap_star = swap_star;
          o.islands = islands;
          o.migration_interval = 20;
          const SolveResult r = solve_memetic(inst, tm, o, rng);
          ASSERT_EQ(r.status, PlanStatus::feasible) << r.reason << " seed " << seed << " " << to_string(objective);
          const double got = objective == Objective::makespan ? r.cost.makespan_s : r.cost.total_distance_m;
          EXPECT_NEAR(got, optimum, 1e-6 * optimum)
              << "seed " << seed << " " << to_string(objective) << " swap_star " << swap_star << " islands " << islands;
        }
    }
  }
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
