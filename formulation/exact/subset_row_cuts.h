#pragma once
// Internal to branch-and-price: subset-row cuts on three tasks (Jepsen, Petersen, Spoorendonk and Pisinger,
// 2008). Any plan has at most one route that visits two or more of three given tasks, since each task is
// served once; in the route master this reads sum_r floor(v_r(S) / 2) x_r <= 1, v_r(S) the visits of route
// r to the set S. The row binds fractional solutions that capacity cuts leave alone (three routes at 1/2,
// each through two of the tasks), and it is non-robust: its dual cannot go onto arcs, so the pricer keeps
// the parity of each cut's visits in its labels (labelling_pricer.h).
//
// The separation enumerates every triple; a cut it returns is violated by the solution given.

#include <array>
#include <cstddef>
#include <vector>

namespace rescueplan::exact::detail {

struct SubsetRowCut {
  std::array<std::size_t, 3> tasks{};  // 0-based, increasing
  double violation = 0.0;              // the solution's left-hand side less 1
};

struct WeightedRoute {
  const std::vector<std::size_t>* tasks = nullptr;  // a visiting order; an ng-route may repeat a task
  double value = 0.0;                               // the route's value in the master's solution
};

// floor(visits of the route to the cut's tasks / 2).
int subset_row_coefficient(const std::array<std::size_t, 3>& cut, const std::vector<std::size_t>& route);

// At most `max_cuts` triples of the n tasks violated by more than `min_violation`, most violated first,
// none of those in `existing`.
std::vector<SubsetRowCut> separate_subset_row_cuts(const std::vector<WeightedRoute>& routes, std::size_t n,
                                                   const std::vector<std::array<std::size_t, 3>>& existing,
                                                   std::size_t max_cuts, double min_violation = 0.05);

}  // namespace rescueplan::exact::detail
