#include "formulation/exact/labelling_pricer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "brute_force.h"
#include "formulation/exact/pricing_slots.h"
#include "formulation/exact/subset_row_cuts.h"

namespace rescueplan::exact {
namespace {

using detail::SubsetRowDual;

// The reduced cost of an elementary route as the master defines it: its length less its tasks' duals, plus
// each subset-row cut's dual for every second visit to its tasks.
double reduced_cost(double cost, const std::vector<std::size_t>& route, const std::vector<double>& duals,
                    const std::vector<SubsetRowDual>& rows) {
  double rc = cost;
  for (std::size_t t : route) rc -= duals[t];
  for (const SubsetRowDual& r : rows) rc += r.dual * detail::subset_row_coefficient(r.tasks, route);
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
// where a join or a dominance test that ignored the cuts would report a route too cheap or miss one.
TEST(LabellingPricer, MatchesEnumerationWithSubsetRowDuals) {
  int priced = 0, cuts_mattered = 0;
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
      std::vector<SubsetRowDual> rows;
      for (int k = 0; k < 4; ++k) {
        std::vector<std::size_t> pick = p.eligible;
        std::shuffle(pick.begin(), pick.end(), gen);
        std::array<std::size_t, 3> triple{pick[0], pick[1], pick[2]};
        std::sort(triple.begin(), triple.end());
        rows.push_back({triple, std::uniform_real_distribution<double>(0.05, 0.5)(gen) * scale});
      }
      detail::PricingProblem with_rows = p;
      with_rows.subset_rows = &rows;
      detail::PricingLimits limits;
      limits.max_columns = 10'000;
      const detail::PricingResult r = detail::price_routes(with_rows, slot.neighbourhoods, duals, limits);
      ASSERT_TRUE(r.complete) << c.instance.name();
      const double expected = enumerated_minimum(p, duals, rows);
      EXPECT_NEAR(r.min_reduced_cost, expected, 1e-7 * scale) << c.instance.name();
      for (const detail::RouteColumn& column : r.columns)
        EXPECT_NEAR(column.reduced_cost, reduced_cost(column.cost, column.tasks, duals, rows), 1e-7 * scale)
            << c.instance.name();
      ++priced;
      cuts_mattered += std::abs(expected - enumerated_minimum(p, duals, {})) > 1e-6 * scale;
    }
  }
  EXPECT_GT(priced, 60);
  EXPECT_GT(cuts_mattered, 15);
}

// Three routes at 1/2, each through two of tasks 0, 1, 2, cover each task once and break the subset-row cut
// on {0, 1, 2} by 1/2; a repeated visit of an ng-route counts with its multiplicity.
TEST(SubsetRowCuts, SeparatesThreeRoutesThroughPairs) {
  const std::vector<std::size_t> a{0, 1, 3}, b{1, 2}, c{2, 0}, d{3};
  const std::vector<detail::WeightedRoute> routes{{&a, 0.5}, {&b, 0.5}, {&c, 0.5}, {&d, 0.5}};
  const std::vector<detail::SubsetRowCut> cuts = detail::separate_subset_row_cuts(routes, 4, {}, 10);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_EQ(cuts[0].tasks, (std::array<std::size_t, 3>{0, 1, 2}));
  EXPECT_NEAR(cuts[0].violation, 0.5, 1e-12);
  EXPECT_TRUE(detail::separate_subset_row_cuts(routes, 4, {{0, 1, 2}}, 10).empty());
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, {0, 5, 0, 1}), 1);
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, {0, 1, 0, 2}), 2);
  EXPECT_EQ(detail::subset_row_coefficient({0, 1, 2}, {3, 1}), 0);
}

}  // namespace
}  // namespace rescueplan::exact
