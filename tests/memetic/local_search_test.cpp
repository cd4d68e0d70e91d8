#include "heuristics/memetic/local_search.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include <gtest/gtest.h>

#include "formulation/load_instance.h"
#include "heuristics/memetic/or_opt.h"
#include "heuristics/memetic/relocate.h"
#include "heuristics/memetic/resequence_route.h"
#include "heuristics/memetic/split.h"
#include "heuristics/memetic/swap_tasks.h"
#include "heuristics/memetic/transfer_task.h"
#include "heuristics/memetic/two_opt.h"
#include "heuristics/memetic/two_opt_star.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

// 30 tasks, 5 UAVs + 3 UGVs that can carry 175 kg of the 196.6 kg asked: no plan exists, so every solution
// is overloaded and the solver drives the load weight to its cap. The local search used to cycle here.
struct Regression {
  Instance instance = load_instance(std::filesystem::path(RESCUEPLAN_TEST_DATA_DIR) /
                                    "regressions/memetic-time-limit-infeasible-30.json");
  TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  SearchData data{instance, travel, 20};
};

const Regression& regression() {
  static const Regression r;
  return r;
}

// The weights the solver reaches: its initial ones, its cap (1e6 cost units per kg or m), and the cap under
// the repair's factor 100.
std::vector<CostEvaluator> evaluators(const SearchData& data) {
  std::vector<CostEvaluator> out;
  for (Objective o : {Objective::makespan, Objective::distance}) {
    const double unit = o == Objective::distance ? 1.0 : 1.0 / data.min_speed();
    for (double w : {1.0, 1e6, 1e8}) out.emplace_back(o, 1e-6, w * unit, w * unit);
  }
  return out;
}

// One random move of a random operator; its evaluated change, after applying it.
double random_move(SearchSolution& s, const CostEvaluator& ce, Rng& rng) {
  const std::size_t node = 1 + rng.below(std::uint64_t{s.data().num_tasks()});
  const std::size_t ru = s.route_of(node), i = s.position_of(node);
  const std::size_t rv = rng.below(std::uint64_t{s.num_routes()});
  const std::size_t j = rng.below(std::uint64_t{s.route(rv).size() + 1});
  double delta = 0.0;
  switch (rng.below(std::uint64_t{7})) {
    case 0:
      delta = Relocate{}.evaluate(s, ce, ru, i, rv, j);
      Relocate{}.apply(s, ru, i, rv, j);
      break;
    case 1: {
      const std::size_t jj = std::max<std::size_t>(j, 1);
      if (s.route(rv).empty()) return 0.0;
      delta = SwapTasks{}.evaluate(s, ce, ru, i, rv, jj);
      SwapTasks{}.apply(s, ru, i, rv, jj);
      break;
    }
    case 2: {
      const std::size_t len = 1 + rng.below(std::uint64_t{3});
      const bool reversed = rng.bernoulli(0.5);
      if (!OrOpt::valid(s, ru, i, len, rv, j)) return 0.0;
      delta = OrOpt{}.evaluate(s, ce, ru, i, len, rv, j, reversed);
      OrOpt{}.apply(s, ru, i, len, rv, j, reversed);
      break;
    }
    case 3: {
      const std::size_t e = i + rng.below(std::uint64_t{s.route(ru).size() - i + 1});
      delta = TwoOpt{}.evaluate(s, ce, ru, i, e);
      TwoOpt{}.apply(s, ru, i, e);
      break;
    }
    case 4:
      delta = TwoOptStar{}.evaluate(s, ce, ru, i, rv, j);
      TwoOptStar{}.apply(s, ru, i, rv, j);
      break;
    case 5:
      delta = TransferTask{}.evaluate(s, ce, ru, i, rv);
      TransferTask{}.apply(s, ru, i, rv);
      break;
    default:
      if (s.route(ru).size() > 10) return 0.0;
      delta = ResequenceRoute{}.evaluate(s, ce, ru);
      ResequenceRoute{}.apply(s, ru);
      break;
  }
  return delta;
}

TEST(LocalSearch, EveryMoveChangesTheCostByItsEvaluationOnTheRegressionInstance) {
  const Regression& r = regression();
  Rng rng(17);
  int checked = 0;
  for (const CostEvaluator& ce : evaluators(r.data)) {
    SearchSolution s(r.data, testing::random_routes(r.data, rng));
    for (int trial = 0; trial < 400; ++trial) {
      const double before = s.cost(ce);
      const double delta = random_move(s, ce, rng);
      const double after = s.cost(ce);
      // Far below the acceptance threshold, so an accepted move always lowers the real cost.
      ASSERT_NEAR(after - before, delta, 1e-2 * improvement_tolerance * std::max(1.0, std::abs(before)))
          << "trial " << trial << " weight " << ce.load_weight() << " objective " << to_string(ce.objective());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6 * 400);
}

TEST(LocalSearch, ReachesALocalOptimumOnTheRegressionInstanceUnderEveryWeight) {
  const Regression& r = regression();
  Rng rng(3);
  std::vector<CostEvaluator> weights = evaluators(r.data);
  // The weights of the solver's run that cycled (`solve --allocation memetic --time-limit 30`): the same
  // solution, cost 24819873.646500859, with ever more "improving" moves applied.
  weights.emplace_back(Objective::makespan, 1e-6, 1.11206e6, 163.501);
  for (const CostEvaluator& ce : weights) {
    for (int start = 0; start < 6; ++start) {
      std::vector<std::size_t> tour(r.data.num_tasks());
      std::iota(tour.begin(), tour.end(), std::size_t{1});
      rng.shuffle(tour);
      const auto routes = split_giant_tour(r.data, ce, tour);  // where the solver starts its searches
      SearchSolution s(r.data, routes ? *routes : testing::random_routes(r.data, rng));
      const double before = s.cost(ce);
      // A guard only: without a deadline a cycling search would hang the test instead of failing it.
      const LocalSearchStats stats = local_search(s, ce, {}, rng, Termination::after_seconds(60.0));
      EXPECT_FALSE(stats.stopped) << "weight " << ce.load_weight() << ": still moving after " << stats.moves << " moves";
      EXPECT_LE(s.cost(ce), before);
      EXPECT_FALSE(s.feasible());  // the fleet cannot carry the demand
    }
  }
}

TEST(LocalSearch, StopsWhenTheTerminationConditionHolds) {
  const Regression& r = regression();
  Rng rng(4);
  const CostEvaluator ce = evaluators(r.data)[0];
  SearchSolution s(r.data, testing::random_routes(r.data, rng));
  const LocalSearchStats stats = local_search(s, ce, {}, rng, Termination::deadline(Termination::Clock::now()));
  EXPECT_TRUE(stats.stopped);
  EXPECT_EQ(stats.moves, 0);
  std::vector<int> served(r.data.num_tasks() + 1, 0);
  for (std::size_t k = 0; k < s.num_routes(); ++k)
    for (std::size_t node : s.tasks_of(k)) ++served[node];
  for (std::size_t t = 1; t <= r.data.num_tasks(); ++t) EXPECT_EQ(served[t], 1);
}

// SearchSolution keeps its totals by the change of each route it replaces and rescans the routes only when
// one of the three longest gets shorter (search_solution.h): after many moves they match a solution built
// from scratch from the same routes, and feasible() agrees exactly.
TEST(LocalSearch, RunningTotalsMatchAFreshSolutionAfterManyMoves) {
  const Regression& r = regression();
  Rng rng(23);
  for (const CostEvaluator& ce : evaluators(r.data)) {
    SearchSolution s(r.data, testing::random_routes(r.data, rng));
    for (int trial = 0; trial < 3000; ++trial) {
      random_move(s, ce, rng);
      if (trial % 500 != 499) continue;
      std::vector<std::vector<std::size_t>> routes;
      for (std::size_t k = 0; k < s.num_routes(); ++k) routes.push_back(s.tasks_of(k));
      const SearchSolution fresh(r.data, routes);
      EXPECT_EQ(s.makespan(), fresh.makespan()) << "trial " << trial;
      EXPECT_NEAR(s.total_distance(), fresh.total_distance(), 1e-9 * fresh.total_distance()) << "trial " << trial;
      EXPECT_NEAR(s.load_excess(), fresh.load_excess(), 1e-9 * std::max(1.0, fresh.load_excess())) << "trial " << trial;
      EXPECT_NEAR(s.range_excess(), fresh.range_excess(), 1e-9 * std::max(1.0, fresh.range_excess())) << "trial " << trial;
      EXPECT_EQ(s.feasible(), fresh.feasible()) << "trial " << trial;
      for (std::size_t a = 0; a < s.num_routes(); ++a)
        for (std::size_t b = 0; b < s.num_routes(); ++b)
          ASSERT_EQ(s.max_duration_except(a, b), fresh.max_duration_except(a, b)) << "trial " << trial;
    }
  }
}

// The local search skips pairs whose routes no move changed since the task's last search (local_search.h);
// under makespan a change of the longest routes elsewhere can make a rejected move improving, so the skip
// also waits for the three longest routes to stand still. At the end no move between a task and one of its
// neighbours of those the paper model tries (u after v, u before v where v is first, the swap, the 2-opt*
// forms) may improve the makespan cost: the search stopped at a true local optimum.
TEST(LocalSearch, MakespanSearchEndsWithNoImprovingGranularMove) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Instance inst = testing::small_instance(seed, 25, 4, 3);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 6);
    const CostEvaluator ce(Objective::makespan, 1e-6, 1e-3, 1e-3);
    Rng rng(seed);
    for (int start = 0; start < 10; ++start) {
      SearchSolution s(data, testing::random_routes(data, rng));
      LocalSearchOptions options;
      options.held_karp_max_tasks = 0;
      ASSERT_FALSE(local_search(s, ce, options, rng).stopped);
      const double threshold = -improvement_tolerance * std::max(1.0, std::abs(s.cost(ce)));
      for (std::size_t u = 1; u <= data.num_tasks(); ++u)
        for (std::size_t v : data.neighbours(u)) {
          const std::size_t ru = s.route_of(u), i = s.position_of(u), rv = s.route_of(v), j = s.position_of(v);
          EXPECT_GE(Relocate{}.evaluate(s, ce, ru, i, rv, j), threshold) << "seed " << seed << " u " << u << " v " << v;
          // Before v only where v is first: elsewhere that is "after v's predecessor", tried only when the
          // predecessor is one of u's neighbours (local_search.cpp, try_pair).
          if (j == 1) {
            EXPECT_GE(Relocate{}.evaluate(s, ce, ru, i, rv, j - 1), threshold) << "seed " << seed << " u " << u << " v " << v;
          }
          EXPECT_GE(SwapTasks{}.evaluate(s, ce, ru, i, rv, j), threshold) << "seed " << seed << " u " << u << " v " << v;
          if (ru != rv) {  // both 2-opt* forms, and with the base in v's place where v is first
            EXPECT_GE(TwoOptStar{}.evaluate(s, ce, ru, i, rv, j), threshold) << "seed " << seed << " u " << u << " v " << v;
            EXPECT_GE(TwoOptStar{}.evaluate(s, ce, ru, i - 1, rv, j - 1), threshold) << "seed " << seed << " u " << u << " v " << v;
            EXPECT_GE(TwoOptStar{}.evaluate_reversed(s, ce, ru, i, rv, j), threshold) << "seed " << seed << " u " << u << " v " << v;
            if (j == 1) {
              EXPECT_GE(TwoOptStar{}.evaluate(s, ce, ru, i, rv, 0), threshold) << "seed " << seed << " u " << u << " v " << v;
              EXPECT_GE(TwoOptStar{}.evaluate_reversed(s, ce, ru, i, rv, 0), threshold) << "seed " << seed << " u " << u << " v " << v;
            }
          }
          ++checked;
        }
    }
  }
  EXPECT_GE(checked, 1000);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
