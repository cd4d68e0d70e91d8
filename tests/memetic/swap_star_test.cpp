#include "heuristics/memetic/swap_star.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "heuristics/memetic/local_search.h"
#include "heuristics/memetic/relocate.h"
#include "heuristics/memetic/swap_tasks.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

TEST(CircleSector, GrowsOnTheNarrowerSideAndOverlapsAcrossZero) {
  CircleSector a(100);
  a.extend(300);
  EXPECT_EQ(a.start(), 100);
  EXPECT_EQ(a.width(), 200);
  a.extend(CircleSector::turn - 100);  // nearer below 100 (200 units) than above 300
  EXPECT_EQ(a.start(), CircleSector::turn - 100);
  EXPECT_EQ(a.width(), 400);
  EXPECT_TRUE(a.contains(0));
  EXPECT_FALSE(a.contains(1000));
  CircleSector b(CircleSector::turn - 50);
  EXPECT_TRUE(overlap(a, b));
  EXPECT_TRUE(overlap(b, a));
  CircleSector c(20000);
  c.extend(30000);
  EXPECT_FALSE(overlap(a, c));
  EXPECT_FALSE(overlap(c, a));
}

// Cost change of giving routes ra and rb these tasks, by set_route on a copy.
double change_of(const SearchSolution& s, const CostEvaluator& ce, std::size_t ra, const std::vector<std::size_t>& ta,
                 std::size_t rb, const std::vector<std::size_t>& tb) {
  SearchSolution copy = s;
  copy.set_route(ra, ta);
  copy.set_route(rb, tb);
  return copy.cost(ce) - s.cost(ce);
}

std::vector<std::size_t> inserted(std::vector<std::size_t> tasks, std::size_t at, std::size_t node) {
  tasks.insert(tasks.begin() + static_cast<std::ptrdiff_t>(at), node);
  return tasks;
}
std::vector<std::size_t> removed(std::vector<std::size_t> tasks, std::size_t at) {
  tasks.erase(tasks.begin() + static_cast<std::ptrdiff_t>(at));
  return tasks;
}

// The cheapest SWAP* or one-sided move between ra and rb by trying every exchange at every pair of positions.
double brute_force_best(const SearchSolution& s, const CostEvaluator& ce, std::size_t ra, std::size_t rb) {
  const std::vector<std::size_t> ta = s.tasks_of(ra), tb = s.tasks_of(rb);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ta.size(); ++i) {
    for (std::size_t q = 0; q <= tb.size(); ++q)
      best = std::min(best, change_of(s, ce, ra, removed(ta, i), rb, inserted(tb, q, ta[i])));
    for (std::size_t j = 0; j < tb.size(); ++j)
      for (std::size_t p = 0; p < ta.size(); ++p)
        for (std::size_t q = 0; q < tb.size(); ++q)
          best = std::min(best, change_of(s, ce, ra, inserted(removed(ta, i), p, tb[j]), rb,
                                          inserted(removed(tb, j), q, ta[i])));
  }
  for (std::size_t j = 0; j < tb.size(); ++j)
    for (std::size_t p = 0; p <= ta.size(); ++p)
      best = std::min(best, change_of(s, ce, ra, inserted(ta, p, tb[j]), rb, removed(tb, j)));
  return best;
}

// Random solutions of small heterogeneous instances (UAVs and UGVs: two matrices, speeds, payloads and
// ranges), both objectives: when some exchange gains, the move found from the three cheapest insertions is
// the best of all exchanges, its estimate is its exact change, and applying it changes the cost by that much.
// Also on asymmetric matrices (d(i, j) + p(j) - p(i) for a small potential p: still a metric, so the
// removal filter holds), where the insertions are not read along the task's row.
TEST(SwapStar, FindsTheBestExchangeOfBruteForce) {
  int compared = 0, improving = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Instance inst = testing::small_instance(seed, 14, 3, 2);
    TravelMatrices tm = testing::euclidean(inst);
    const bool asymmetric = seed > 4;
    if (asymmetric)
      for (DistanceMatrix* m : {&tm.air, &tm.ground})
        for (std::size_t i = 0; i < m->size(); ++i)
          for (std::size_t j = 0; j < m->size(); ++j)
            if (i != j) (*m)(i, j) += 1e-3 * static_cast<double>(j % 7) - 1e-3 * static_cast<double>(i % 7);
    const SearchData data(inst, tm, 6);
    for (std::size_t v = 0; v < data.num_vehicles(); ++v) ASSERT_EQ(data.vehicle(v).symmetric, !asymmetric);
    Rng rng(seed);
    for (Objective objective : {Objective::makespan, Objective::distance}) {
      const CostEvaluator ce = testing::evaluator(objective);
      for (int trial = 0; trial < 60; ++trial) {
        SearchSolution s(data, testing::random_routes(data, rng));
        const std::size_t ra = rng.below(std::uint64_t{s.num_routes()});
        const std::size_t rb = rng.below(std::uint64_t{s.num_routes()});
        if (ra == rb || s.route(ra).empty() || s.route(rb).empty()) continue;
        const double tolerance = 1e-7 * std::max(1.0, std::abs(s.cost(ce)));
        SwapStar star;
        const SwapStarMove m = star.best(s, ce, ra, 0, rb, 0);
        const double brute = brute_force_best(s, ce, ra, rb);
        // Pairs that cannot gain are not priced to the end (the filter), so only a gain is matched.
        if (brute >= -tolerance) {
          EXPECT_TRUE(!m.found() || m.delta >= -tolerance) << "seed " << seed << " trial " << trial;
          continue;
        }
        ASSERT_TRUE(m.found()) << "seed " << seed << " trial " << trial;
        EXPECT_NEAR(m.delta, brute, tolerance) << "seed " << seed << " trial " << trial << " " << to_string(objective);
        const double exact = SwapStar::exact_delta(s, ce, m);
        EXPECT_NEAR(exact, m.delta, tolerance);
        const double before = s.cost(ce);
        SwapStar::apply(s, m);
        EXPECT_NEAR(s.cost(ce) - before, exact, tolerance);
        std::vector<int> served(data.num_tasks() + 1, 0);
        for (std::size_t r = 0; r < s.num_routes(); ++r)
          for (std::size_t node : s.tasks_of(r)) ++served[node];
        for (std::size_t t = 1; t <= data.num_tasks(); ++t) ASSERT_EQ(served[t], 1);
        ++compared;
        improving += exact < 0.0;
      }
    }
  }
  EXPECT_GE(compared, 50);
  EXPECT_GE(improving, 50);
}

// The insertions kept per route while its version stands give what a fresh computation gives, move after
// move, as long as every change of a route changes its version.
TEST(SwapStar, KeptInsertionsFollowTheRoutesChanges) {
  const Instance inst = testing::small_instance(7, 14, 3, 2);
  const TravelMatrices tm = testing::euclidean(inst);
  const SearchData data(inst, tm, 6);
  const CostEvaluator ce = testing::evaluator(Objective::distance);
  Rng rng(7);
  SearchSolution s(data, testing::random_routes(data, rng));
  std::vector<std::int64_t> version(s.num_routes(), 0);
  SwapStar kept;
  int applied = 0;
  for (int step = 0; step < 200; ++step) {
    const std::size_t ra = rng.below(std::uint64_t{s.num_routes()});
    const std::size_t rb = rng.below(std::uint64_t{s.num_routes()});
    if (ra == rb || s.route(ra).empty() || s.route(rb).empty()) continue;
    const SwapStarMove m = kept.best(s, ce, ra, version[ra], rb, version[rb]);
    SwapStar fresh;
    const SwapStarMove f = fresh.best(s, ce, ra, 0, rb, 0);
    ASSERT_EQ(m.delta, f.delta) << "step " << step;
    ASSERT_EQ(SwapStar::tasks_after(s, m, true), SwapStar::tasks_after(s, f, true));
    ASSERT_EQ(SwapStar::tasks_after(s, m, false), SwapStar::tasks_after(s, f, false));
    if (SwapStar::exact_delta(s, ce, m) < 0.0) {
      SwapStar::apply(s, m);
      version[ra] = version[rb] = step + 1;
      ++applied;
    }
  }
  EXPECT_GE(applied, 10);
}

// Two vehicles of 3 kg, six tasks of 1 kg, full routes in their best order: a relocate overloads a route,
// and no swap of two tasks in place shortens the plan, but B's first task at the end of A, and A's first in
// its place, does (found by enumeration). Distances are Euclidean in metres.
struct FullRoutes {
  Instance instance = [] {
    Instance::Data d;
    d.name = "swap-star-full-routes";
    d.bounds = {{-200, -200}, {200, 200}};
    const geometry::Point at[] = {{-30, -50}, {60, 20}, {90, 70}, {30, 90}, {-50, 100}, {-10, 40}};
    const char* ids[] = {"T1", "T2", "T3", "T4", "T5", "T6"};
    for (int k = 0; k < 6; ++k) d.tasks.push_back({ids[k], at[k], 1.0, 0.0});
    d.vehicle_types = {{"uav", VehicleKind::air, 2, 10.0, 1e6, 3.0, 1.0, 0.0}};
    return Instance(d);
  }();
  TravelMatrices travel = testing::euclidean(instance);
  SearchData data{instance, travel, 5};
  CostEvaluator ce{Objective::distance, 0.0, 1e4, 1e4};
  std::vector<std::vector<std::size_t>> routes{{1, 2, 3}, {4, 5, 6}};
};

TEST(SwapStar, FindsAnExchangeNoRelocateOrSwapFinds) {
  const FullRoutes f;
  SearchSolution s(f.data, f.routes);
  const double before = s.cost(f.ce);
  EXPECT_NEAR(before, 633.4871119702268, 1e-9);
  for (std::size_t ru = 0; ru < 2; ++ru)
    for (std::size_t i = 1; i <= 3; ++i)
      for (std::size_t rv = 0; rv < 2; ++rv) {
        for (std::size_t j = 0; j <= 3; ++j) EXPECT_GE(Relocate{}.evaluate(s, f.ce, ru, i, rv, j), -1e-9);
        for (std::size_t j = 1; j <= 3; ++j) EXPECT_GE(SwapTasks{}.evaluate(s, f.ce, ru, i, rv, j), -1e-9);
      }
  SwapStar star;
  const SwapStarMove m = star.best(s, f.ce, 0, 0, 1, 0);
  ASSERT_TRUE(m.found());
  EXPECT_NEAR(SwapStar::exact_delta(s, f.ce, m), 602.6480153783646 - before, 1e-9);
  EXPECT_EQ(SwapStar::tasks_after(s, m, true), (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_EQ(SwapStar::tasks_after(s, m, false), (std::vector<std::size_t>{1, 5, 6}));
  SwapStar::apply(s, m);
  EXPECT_NEAR(s.cost(f.ce), 602.6480153783646, 1e-9);
  EXPECT_TRUE(s.feasible());
}

// Local searches from random solutions, with SWAP*: never above where they started, never below where a
// second pass of the same search stops (a local optimum), and the same for the same generator state.
TEST(SwapStar, LocalSearchWithItIsDeterministicAndNeverWorsens) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Instance inst = testing::small_instance(seed, 30, 6, 3);
    const TravelMatrices tm = testing::euclidean(inst);
    const SearchData data(inst, tm, 8);
    for (Objective objective : {Objective::makespan, Objective::distance}) {
      const CostEvaluator ce = testing::evaluator(objective);
      Rng start(seed);
      const auto routes = testing::random_routes(data, start);
      SearchSolution a(data, routes), b(data, routes);
      const double before = a.cost(ce);
      Rng ra(seed + 100), rb(seed + 100);
      const LocalSearchStats sa = local_search(a, ce, LocalSearchOptions{}, ra);
      local_search(b, ce, LocalSearchOptions{}, rb);
      EXPECT_EQ(a.to_routes(), b.to_routes());
      EXPECT_EQ(a.cost(ce), b.cost(ce));
      EXPECT_LE(a.cost(ce), before);
      EXPECT_GT(sa.moves, 0);
      SwapStar star;  // a local optimum: no SWAP* between overlapping routes is left that improves
      for (std::size_t r1 = 0; r1 < a.num_routes(); ++r1)
        for (std::size_t r2 = r1 + 1; r2 < a.num_routes(); ++r2) {
          if (a.route(r1).empty() || a.route(r2).empty() || !star.sectors_overlap(a, r1, 0, r2, 0)) continue;
          const SwapStarMove m = star.best(a, ce, r1, 0, r2, 0);
          if (m.found()) {
            EXPECT_GE(SwapStar::exact_delta(a, ce, m), -improvement_tolerance * std::max(1.0, std::abs(a.cost(ce))));
          }
        }
    }
  }
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
