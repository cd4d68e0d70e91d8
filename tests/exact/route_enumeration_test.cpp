#include "formulation/exact/route_enumeration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <random>

#include "brute_force.h"
#include "formulation/exact/pricing_slots.h"
#include "formulation/exact/subset_row_cuts.h"

namespace rescueplan::exact {
namespace {

using detail::SubsetRowDual;

constexpr double inf = std::numeric_limits<double>::infinity();

// The reduced cost of an elementary route as branch-and-price's master defines it: its length, less its
// tasks' duals, plus the arc penalties it uses (capacity-cut duals), plus each subset-row cut's dual for every
// pair of visits to its tasks within its memory.
double reduced_cost(const detail::PricingProblem& p, double cost, const std::vector<std::size_t>& route,
                    const std::vector<double>& duals, const std::vector<SubsetRowDual>& rows) {
  const std::size_t size = p.tasks->size() + 1;
  double rc = cost;
  std::size_t from = 0;
  for (std::size_t t : route) {
    rc -= duals[t];
    rc += (*p.arc_penalty)[from * size + t + 1];
    from = t + 1;
  }
  rc += (*p.arc_penalty)[from * size];
  for (const SubsetRowDual& r : rows) rc += r.dual * detail::subset_row_coefficient(r.tasks, r.memory, route);
  return rc;
}

struct Cheapest {
  double cost = inf;
  double reduced_cost = inf;        // of the cheapest
  double least_reduced_cost = inf;  // of any order within the threshold
};

// By task set: the least cost of an elementary route within the threshold, over every order of every set
// that route_cost_if_feasible accepts. `near` counts routes within 1e-7 of the threshold, which rounding
// could put on either side.
std::map<std::uint64_t, Cheapest> brute_force(const detail::PricingProblem& p, const std::vector<double>& duals,
                                              const std::vector<SubsetRowDual>& rows, double threshold, int& near) {
  std::map<std::uint64_t, Cheapest> best;
  std::vector<std::size_t> route;
  std::uint64_t set = 0;
  const std::function<void()> grow = [&] {
    for (std::size_t i = 0; i < p.eligible.size(); ++i) {
      if (set >> i & 1u) continue;
      route.push_back(p.eligible[i]);
      set |= std::uint64_t{1} << i;
      if (const double cost = detail::route_cost_if_feasible(p, route); cost >= 0.0) {
        const double rc = reduced_cost(p, cost, route, duals, rows);
        near += std::abs(rc - threshold) < 1e-7;
        if (rc <= threshold) {
          Cheapest& b = best[set];
          if (cost < b.cost) {
            b.cost = cost;
            b.reduced_cost = rc;
          }
          b.least_reduced_cost = std::min(b.least_reduced_cost, rc);
        }
      }
      grow();
      set &= ~(std::uint64_t{1} << i);
      route.pop_back();
    }
  };
  grow();
  return best;
}

// Against brute force on random small problems, with random duals, capacity-cut-like arc penalties (negative
// on some arcs, a few arcs forbidden) and subset-row cuts half with limited memory, and mission deadlines on
// a third: the enumeration returns exactly the task sets some route within the threshold serves, each with
// the least cost such a route has, in a feasible order whose reduced cost is within the threshold.
TEST(RouteEnumeration, ListsTheCheapestRouteOfEverySetWithinTheThreshold) {
  int compared = 0, nonempty = 0, dominance_mattered = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const std::size_t n = 4 + seed % 5;
    const auto c = seed % 3 == 2 ? testing::random_mission_case(seed, n, seed % 2 == 0)
                                 : testing::random_case(seed, n, seed % 2 == 1);
    const std::vector<detail::TypeSlot> slots = detail::type_slots(c.instance, c.travel, 8, true);
    std::mt19937_64 gen(seed);
    for (const detail::TypeSlot& slot : slots) {
      detail::PricingProblem p = slot.problem;
      if (p.eligible.size() < 2 || !detail::enumeration_unsupported(p).empty()) continue;
      const DistanceMatrix& d = *p.matrix;
      std::vector<double> duals(n, 0.0);
      double scale = 1.0;
      for (std::size_t t : p.eligible) {
        duals[t] = std::uniform_real_distribution<double>(0.3, 1.1)(gen) * (d(0, t + 1) + d(t + 1, 0));
        scale = std::max(scale, duals[t]);
      }
      const std::size_t size = n + 1;
      std::vector<double> penalty(size * size, 0.0);
      for (double& x : penalty) {
        const double u = std::uniform_real_distribution<double>(0.0, 1.0)(gen);
        if (u < 0.05) x = inf;
        else if (u < 0.3) x = -std::uniform_real_distribution<double>(0.0, 0.2)(gen) * scale;
      }
      p.arc_penalty = &penalty;
      const std::vector<SubsetRowDual> rows =
          p.eligible.size() >= 3 ? testing::random_subset_rows(p.eligible, n, 4, scale, gen) : std::vector<SubsetRowDual>{};
      p.subset_rows = &rows;
      const double threshold = std::uniform_real_distribution<double>(-0.5, 0.5)(gen) * scale;
      int near = 0;
      const std::map<std::uint64_t, Cheapest> expected = brute_force(p, duals, rows, threshold, near);
      if (near > 0) continue;
      detail::EnumerationLimits limits;
      limits.threshold = threshold;
      const detail::EnumerationResult r = detail::enumerate_routes(p, duals, limits);
      ASSERT_TRUE(r.complete) << c.instance.name();
      std::map<std::uint64_t, double> found;
      for (const detail::RouteColumn& route : r.routes) {
        std::uint64_t set = 0;
        for (std::size_t t : route.tasks) {
          const auto at = std::find(p.eligible.begin(), p.eligible.end(), t) - p.eligible.begin();
          EXPECT_FALSE(set >> at & 1u) << c.instance.name() << ": a task twice";
          set |= std::uint64_t{1} << at;
        }
        EXPECT_TRUE(found.emplace(set, route.cost).second) << c.instance.name() << ": a set twice";
        const double cost = detail::route_cost_if_feasible(p, route.tasks);
        ASSERT_GE(cost, 0.0) << c.instance.name() << ": an infeasible route";
        EXPECT_NEAR(cost, route.cost, 1e-9 * scale) << c.instance.name();
        EXPECT_NEAR(route.reduced_cost, reduced_cost(p, cost, route.tasks, duals, rows), 1e-7 * scale) << c.instance.name();
        EXPECT_LE(route.reduced_cost, threshold + 1e-9 * scale) << c.instance.name();
      }
      ASSERT_EQ(found.size(), expected.size()) << c.instance.name();
      for (const auto& [set, best] : expected) {
        ASSERT_TRUE(found.count(set)) << c.instance.name() << ": set " << set << " missing";
        EXPECT_NEAR(found.at(set), best.cost, 1e-9 * scale) << c.instance.name() << ": set " << set;
        // A set whose cheapest route has a higher reduced cost than another of its orders: the dominance
        // must keep the cheap one, not the one of least reduced cost.
        dominance_mattered += best.reduced_cost > best.least_reduced_cost + 1e-9 * scale;
      }
      ++compared;
      nonempty += !expected.empty();
    }
  }
  EXPECT_GT(compared, 60);
  EXPECT_GT(nonempty, 40);
  EXPECT_GT(dominance_mattered, 10);
}

// Limits end the search honestly: a label or route budget that is too small leaves it incomplete and empty.
TEST(RouteEnumeration, ALimitLeavesItIncomplete) {
  const auto c = testing::random_case(7, 8, false);
  const std::vector<detail::TypeSlot> slots = detail::type_slots(c.instance, c.travel, 8, true);
  int tried = 0;
  for (const detail::TypeSlot& slot : slots) {
    if (!detail::enumeration_unsupported(slot.problem).empty()) continue;
    ++tried;
    const std::vector<double> duals(c.instance.num_tasks(), 1e6);  // every route is within the threshold
    detail::EnumerationLimits limits;
    limits.threshold = 0.0;
    const detail::EnumerationResult all = detail::enumerate_routes(slot.problem, duals, limits);
    ASSERT_TRUE(all.complete);
    ASSERT_GT(all.routes.size(), 2u);
    limits.max_routes = all.routes.size() - 1;
    const detail::EnumerationResult fewer = detail::enumerate_routes(slot.problem, duals, limits);
    EXPECT_FALSE(fewer.complete);
    EXPECT_TRUE(fewer.routes.empty());
    limits.max_routes = 1'000'000;
    limits.max_labels = 2;
    EXPECT_FALSE(detail::enumerate_routes(slot.problem, duals, limits).complete);
  }
  EXPECT_GT(tried, 0);
}

}  // namespace
}  // namespace rescueplan::exact
