// The rounded capacity cut separation against every subset of tasks, on fractional flows shaped like a
// route master's solution: a convex combination of plans, each serving every task once.

#include "formulation/exact/capacity_cuts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <vector>

namespace rescueplan::exact {
namespace {

struct FlowCase {
  std::vector<double> flow;  // (n + 1)^2, node 0 the base
  std::vector<double> demand;
  double capacity = 0.0;
};

// Plans that ignore the capacity, so that the mix breaks some cuts and not others.
FlowCase random_flow(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 gen(seed);
  FlowCase c;
  c.capacity = 100.0;
  std::uniform_real_distribution<double> demand(5.0, 70.0);
  for (std::size_t t = 0; t < n; ++t) c.demand.push_back(std::round(demand(gen)));
  const std::size_t size = n + 1;
  c.flow.assign(size * size, 0.0);
  const int plans = std::uniform_int_distribution<int>(2, 5)(gen);
  std::vector<double> weight(plans);
  for (double& w : weight) w = std::uniform_real_distribution<double>(0.1, 1.0)(gen);
  const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
  for (int p = 0; p < plans; ++p) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), gen);
    std::size_t from = 0;
    for (std::size_t k = 0; k < n; ++k) {
      // Back to the base now and then: routes of 1 to about 4 tasks.
      if (k > 0 && std::bernoulli_distribution(0.3)(gen)) {
        c.flow[from * size] += weight[p] / total;
        from = 0;
      }
      c.flow[from * size + order[k] + 1] += weight[p] / total;
      from = order[k] + 1;
    }
    c.flow[from * size] += weight[p] / total;
  }
  return c;
}

double into(const FlowCase& c, const std::vector<bool>& in_set) {
  const std::size_t size = c.demand.size() + 1;
  double sum = 0.0;
  for (std::size_t j = 0; j < c.demand.size(); ++j) {
    if (!in_set[j]) continue;
    sum += c.flow[j + 1];
    for (std::size_t i = 0; i < c.demand.size(); ++i)
      if (!in_set[i]) sum += c.flow[(i + 1) * size + j + 1];
  }
  return sum;
}

double rounded_rhs(const FlowCase& c, const std::vector<bool>& in_set) {
  double d = 0.0;
  for (std::size_t t = 0; t < c.demand.size(); ++t)
    if (in_set[t]) d += c.demand[t];
  return std::ceil(d / c.capacity - 1e-9);
}

// Every cut returned is valid and correctly valued, and on these small cases the separation finds the most
// violated set of all (it is a heuristic: the count of misses is what the test pins).
TEST(CapacityCuts, FindsTheMostViolatedSetOnSmallFlows) {
  int violated_cases = 0, found_most = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const std::size_t n = 4 + seed % 7;  // 4..10 tasks
    const FlowCase c = random_flow(seed, n);
    double most = 0.0;
    for (std::uint32_t mask = 1; mask < (1u << n); ++mask) {
      std::vector<bool> in_set(n);
      for (std::size_t t = 0; t < n; ++t) in_set[t] = (mask >> t) & 1u;
      const double rhs = rounded_rhs(c, in_set);
      if (rhs >= 2.0) most = std::max(most, rhs - into(c, in_set));
    }
    const std::vector<detail::CapacityCut> cuts = detail::separate_capacity_cuts(c.flow, c.demand, c.capacity, 50);
    std::set<std::vector<bool>> sets;
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      const detail::CapacityCut& cut = cuts[k];
      EXPECT_TRUE(sets.insert(cut.in_set).second) << "seed " << seed;
      EXPECT_EQ(cut.rhs, rounded_rhs(c, cut.in_set)) << "seed " << seed;
      EXPECT_GE(cut.rhs, 2.0) << "seed " << seed;
      EXPECT_NEAR(cut.violation, cut.rhs - into(c, cut.in_set), 1e-9) << "seed " << seed;
      EXPECT_GT(cut.violation, 1e-3) << "seed " << seed;
      if (k > 0) {
        EXPECT_LE(cut.violation, cuts[k - 1].violation) << "seed " << seed;
      }
    }
    if (most <= 1e-3) {
      EXPECT_TRUE(cuts.empty()) << "seed " << seed;
      continue;
    }
    ++violated_cases;
    if (cuts.empty()) {
      ADD_FAILURE() << "seed " << seed << ": a set is violated by " << most << ", and no cut was found";
      continue;
    }
    EXPECT_LE(cuts[0].violation, most + 1e-9) << "seed " << seed;
    if (cuts[0].violation >= most - 1e-9) ++found_most;
  }
  EXPECT_GE(violated_cases, 200);
  EXPECT_GE(found_most, violated_cases - 3) << found_most << " of " << violated_cases;
}

}  // namespace
}  // namespace rescueplan::exact
