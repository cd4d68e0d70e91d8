#pragma once
// Internal to branch-and-price: subset-row cuts on three tasks (Jepsen, Petersen, Spoorendonk and Pisinger,
// 2008). Any plan has at most one route that visits two or more of three given tasks, since each task is
// served once; in the route master this reads sum_r floor(v_r(S) / 2) x_r <= 1, v_r(S) the visits of route
// r to the set S. The row binds fractional solutions that capacity cuts leave alone (three routes at 1/2,
// each through two of the tasks), and it is non-robust: its dual cannot go onto arcs, so the pricer keeps
// the parity of each cut's visits in its labels (labelling_pricer.h).
//
// Each cut has a limited memory M, a set of tasks holding S (Pecin, Pessoa, Poggi, Uchoa and Santos, 2017):
// a route forgets its odd visit to S when it leaves M, so its coefficient counts the pairs of visits to S
// with nothing outside M between them. That is a weaker but still valid cut, and where a label has left M the
// parity no longer splits the pricer's dominance, which is what keeps the labelling fast with many cuts. The
// separation takes the smallest memory with which the solution breaks the cut as much as with no limit: the
// tasks between the paired visits of its routes.
//
// The separation enumerates every triple; a cut it returns is violated by the solution given.

#include <array>
#include <cstddef>
#include <vector>

namespace rescueplan::exact::detail {

struct SubsetRowCut {
  std::array<std::size_t, 3> tasks{};  // 0-based, increasing
  std::vector<bool> memory;            // by task, holding `tasks`; empty: every task (no limit)
  double violation = 0.0;              // the solution's left-hand side less 1
};

struct WeightedRoute {
  const std::vector<std::size_t>* tasks = nullptr;  // a visiting order; an ng-route may repeat a task
  double value = 0.0;                               // the route's value in the master's solution
};

// The pairs of visits of the route to the cut's tasks with no task outside the memory between them (with no
// limit, floor(visits / 2)).
int subset_row_coefficient(const std::array<std::size_t, 3>& tasks, const std::vector<bool>& memory,
                           const std::vector<std::size_t>& route);

// At most `max_cuts` triples of the n tasks violated by more than `min_violation`, most violated first,
// none of those in `existing`.
std::vector<SubsetRowCut> separate_subset_row_cuts(const std::vector<WeightedRoute>& routes, std::size_t n,
                                                   const std::vector<std::array<std::size_t, 3>>& existing,
                                                   std::size_t max_cuts, double min_violation = 0.05);

}  // namespace rescueplan::exact::detail
