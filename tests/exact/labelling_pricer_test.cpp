#include "formulation/exact/labelling_pricer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "brute_force.h"
#include "formulation/exact/pricing_slots.h"
#include "formulation/exact/subset_row_cuts.h"

namespace rescueplan::exact {
namespace {

using detail::SubsetRowDual;

// The reduced cost of an elementary route as the master defines it: its length less its tasks' duals, plus
// each subset-row cut's dual for every pair of visits to its tasks within its memory.
double reduced_cost(double cost, const std::vector<std::size_t>& route, const std::vector<double>& duals,
                    const std::vector<SubsetRowDual>& rows) {
  double rc = cost;
  for (std::size_t t : route) rc -= duals[t];
  for (const SubsetRowDual& r : rows) rc += r.dual * detail::subset_row_coefficient(r.tasks, r.memory, route);
  return rc;
}

// The least reduced cost over every elementary route the problem admits (route_cost_if_feasible decides).
double enumerated_minimum(const detail::PricingProblem& p, const std::vector<double>& duals,
                          const std::vector<SubsetRowDual>& rows) {
  double best = 0.0;
  std::vector<std::size_t> route;
  std::vector<bool> used(p.tasks->size(), false);
  const std::function<void()> grow = [&] {
    for (std::size_t t : p.eligible) {
      if (used[t]) continue;
      route.push_back(t);
      used[t] = true;
      if (const double cost = detail::route_cost_if_feasible(p, route); cost >= 0.0)
        best = std::min(best, reduced_cost(cost, route, duals, rows));
      grow();  // a route over its range here may still be cut short elsewhere: every order is tried
      used[t] = false;
      route.pop_back();
    }
  };
  grow();
  return best;
}

// With ng-neighbourhoods as large as the task set every ng-route is elementary, so the pricer's proven
// least reduced cost must equal the enumerated one, with subset-row duals charged on the labels: in its
// bidirectional mode (no deadlines: the plain scenarios) and forward only (the mission scenarios' deadlines),
// where a join or a dominance test that ignored the cuts would report a route too cheap or miss one. Half
// the cuts have a limited memory (their three tasks and some others), half none; some cases hold more than
// 64 cuts.
TEST(LabellingPricer, MatchesEnumerationWithSubsetRowDuals) {
  int priced = 0, cuts_mattered = 0, ranges_mattered = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const std::size_t n = 4 + seed % 4;
    const auto c = seed % 3 == 2 ? testing::random_mission_case(seed, n, seed % 2 == 0)
                                 : testing::random_case(seed, n, seed % 2 == 1);
    const std::vector<detail::TypeSlot> slots = detail::type_slots(c.instance, c.travel, 32, true);
    std::mt19937_64 gen(seed);
    for (const detail::TypeSlot& slot : slots) {
      const detail::PricingProblem& p = slot.problem;
      if (p.eligible.size() < 3) continue;
      const DistanceMatrix& d = *p.matrix;
      // Duals near each task's round trip, so that routes of several tasks have negative reduced costs.
      std::vector<double> duals(n, 0.0);
      double scale = 0.0;
      for (std::size_t t : p.eligible) {
        duals[t] = std::uniform_real_distribution<double>(0.4, 1.1)(gen) * (d(0, t + 1) + d(t + 1, 0));
        scale = std::max(scale, duals[t]);
      }
      // Every fifth case holds more cuts than one word of label bits, each cheaper.
      const int cuts = seed % 5 == 0 ? 70 : 4;
      const double share = seed % 5 == 0 ? 0.05 : 1.0;
      const std::vector<SubsetRowDual> rows = testing::random_subset_rows(p.eligible, n, cuts, share * scale, gen);
      // Also without a range, where the dominance leaves the length (and, without deadlines, the time) out,
      // and with one just above the farthest round trip, where the length decides which labels may go on.
      double farthest = 0.0;
      for (std::size_t t : p.eligible) farthest = std::max(farthest, d(0, t + 1) + d(t + 1, 0));
      for (const int range_case : {0, 1, 2}) {
        const bool unlimited_range = range_case == 1;
        detail::PricingProblem with_rows = p;
        with_rows.subset_rows = &rows;
        if (unlimited_range) with_rows.range_m = std::numeric_limits<double>::infinity();
        if (range_case == 2) with_rows.range_m = std::min(p.range_m, 1.3 * farthest);
        detail::PricingLimits limits;
        limits.max_columns = 10'000;
        const detail::PricingResult r = detail::price_routes(with_rows, slot.neighbourhoods, duals, limits);
        ASSERT_TRUE(r.complete) << c.instance.name();
        detail::PricingProblem plain = with_rows;
        plain.subset_rows = nullptr;
        const double expected = enumerated_minimum(plain, duals, rows);
        EXPECT_NEAR(r.min_reduced_cost, expected, 1e-7 * scale) << c.instance.name() << (unlimited_range ? ", no range" : "");
        for (const detail::RouteColumn& column : r.columns)
          EXPECT_NEAR(column.reduced_cost, reduced_cost(column.cost, column.tasks, duals, rows), 1e-7 * scale)
              << c.instance.name();
        ++priced;
        cuts_mattered += std::abs(expected - enumerated_minimum(plain, duals, {})) > 1e-6 * scale;
        ranges_mattered += unlimited_range && std::abs(expected - enumerated_minimum(p, duals, rows)) > 1e-6 * scale;
      }
    }
  }
  EXPECT_GT(priced, 180);
  EXPECT_GT(cuts_mattered, 45);
  EXPECT_GE(ranges_mattered, 3);  // where the range binds, the unlimited runs are a different problem
}

// Three routes at 1/2, each through two of tasks 0, 1, 2, cover each task once and break the subset-row cut
// on {0, 1, 2} by 1/2. Its memory is the three tasks and task 3, which one route visits between its pair
// (task 4, outside any pair, is left out); a repeated visit of an ng-route counts with its multiplicity.
TEST(SubsetRowCuts, SeparatesThreeRoutesThroughPairsWithTheirMemory) {
  const std::vector<std::size_t> a{4, 0, 3, 1}, b{1, 2}, c{2, 0}, d{3}, e{4};
  const std::vector<detail::WeightedRoute> routes{{&a, 0.5}, {&b, 0.5}, {&c, 0.5}, {&d, 0.5}, {&e, 0.5}};
  const std::vector<detail::SubsetRowCut> cuts = detail::separate_subset_row_cuts(routes, 5, {}, 10);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_EQ(cuts[0].tasks, (std::array<std::size_t, 3>{0, 1, 2}));
  EXPECT_EQ(cuts[0].memory, (std::vector<bool>{true, true, true, true, false}));
  EXPECT_NEAR(cuts[0].violation, 0.5, 1e-12);
  EXPECT_TRUE(detail::separate_subset_row_cuts(routes, 5, {{0, 1, 2}}, 10).empty());
  const std::vector<bool> unlimited;
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, unlimited, {0, 5, 0, 1}), 1);
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, unlimited, {0, 1, 0, 2}), 2);
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, unlimited, {3, 1}), 0);
  // Leaving the memory between two visits forgets the first.
  const std::vector<bool> memory{true, true, true, false, false};
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, memory, {0, 3, 1}), 0);
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, memory, {0, 3, 1, 2}), 1);
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, memory, {0, 1, 4, 2}), 1);
}

}  // namespace
}  // namespace rescueplan::exact
