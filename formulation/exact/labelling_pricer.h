#pragma once
// Internal to column generation: the pricing problem of the set-partitioning master, one vehicle type at a
// time, solved by forward labelling over ng-routes (docs/exact.md, "Column generation").
//
// A route leaves the base, visits tasks, returns; it keeps the type's payload, range, an optional duration
// limit and every task's deadline within the sortie (a sortie that starts at 0 arrives no later than one that
// starts after earlier sorties, so this is a relaxation of the plan's rule). Routes may revisit a task when
// the task left the route's ng-memory: the priced set contains every elementary route, so the minimum found
// over it is a lower bound on the minimum over elementary routes.

#include <array>
#include <chrono>
#include <cstddef>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/instance.h"

namespace rescueplan::exact::detail {

inline constexpr std::size_t max_subset_rows = 128;  // a label holds a bit for each

struct SubsetRowDual {
  std::array<std::size_t, 3> tasks{};  // 0-based
  std::vector<bool> memory;            // by task, holding `tasks`; empty: every task (subset_row_cuts.h)
  double dual = 0.0;                   // > 0
};

struct PricingProblem {
  // The type's travel matrix, as plans are measured (leg by leg, not closed under shortest paths).
  const DistanceMatrix* matrix = nullptr;
  // The same matrix closed under shortest paths (null: `matrix` itself): the least length of any way back to
  // the base, which prunes a label that could not return within range. The direct leg is no such bound on
  // a matrix without the triangle inequality, where going back through other tasks can be shorter.
  const DistanceMatrix* return_lengths = nullptr;
  const std::vector<Task>* tasks = nullptr;
  std::vector<std::size_t> eligible;  // 0-based tasks the type could serve on a route of their own
  double speed_mps = 1.0;
  double payload_kg = 0.0;
  double range_m = 0.0;
  double duration_limit_s = 0.0;  // +infinity: none
  bool distance_cost = true;      // a route costs its length; otherwise nothing (the feasibility master) ...
  // ... or, with latency_cost (distance_cost false), the sum over its tasks of priority x arrival, timed from
  // 0: a later sortie of a plan arrives later, so this is a lower bound on the route's latency in any plan.
  bool latency_cost = false;
  // A column may be a vehicle's whole schedule: up to `sorties` sorties, each back at the base and
  // `turnaround_s` there before the next, the first leaving at `start_s` (arrivals and deadlines count from 0
  // of the mission). route_cost_if_feasible takes a task list as one sortie.
  std::size_t sorties = 1;
  double turnaround_s = 0.0;
  double start_s = 0.0;
  std::size_t ng_size = 8;        // each task's ng-neighbourhood: itself and its ng_size - 1 nearest
  // Optional, by node index (0 the base, t + 1 task t) row-major over (tasks + 1)^2: added to the reduced
  // cost of every use of the arc (the duals of branch-and-price's capacity cuts); +infinity forbids the arc
  // (its branching decisions). Null: every arc allowed at no extra cost.
  const std::vector<double>* arc_penalty = nullptr;
  // Optional: branch-and-price's subset-row cuts with a positive dual, at most max_subset_rows. A route pays `dual` for
  // every pair of visits to the cut's three tasks with no task outside its memory between them (the cut's
  // row in the master is -pairs x_r >= -1). Null or empty: no such cut.
  const std::vector<SubsetRowDual>* subset_rows = nullptr;
};

// A route as the master sees it: its tasks in order (a task may repeat on an ng-route) and its cost.
struct RouteColumn {
  std::vector<std::size_t> tasks;
  double cost = 0.0;
  double reduced_cost = 0.0;
};

struct PricingLimits {
  bool exact = true;                    // false: keep few labels per task and level, a heuristic
  std::size_t labels_per_task = 4;      // for the heuristic
  std::size_t max_columns = 30;         // the most negative routes returned
  // Routes are returned when their reduced cost is below this: the master's dual of the type's route-count
  // row (<= 0) less a tolerance, so that only routes with a negative reduced cost in the master come back.
  double column_below = -1e-9;
  std::size_t max_labels = 3'000'000;   // exact pricing gives up beyond it
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

struct PricingResult {
  std::vector<RouteColumn> columns;  // reduced cost < column_below, most negative first
  // A lower bound on min(0, least reduced cost over all ng-routes) when `bounded`: exactly that minimum when
  // also `complete`; for an exact run cut by a limit, the least over the labels not yet extended of their
  // reduced cost plus the completion bound. A heuristic run proves nothing (bounded = false).
  double min_reduced_cost = 0.0;
  bool complete = false;  // exact and not cut: `columns` holds the most negative routes of all
  bool bounded = false;
  std::size_t labels = 0;
};

// The neighbourhoods, built once per type: for each task, itself first and then its nearest eligible tasks.
std::vector<std::vector<std::size_t>> ng_neighbourhoods(const PricingProblem& problem);

// Reduced cost of a route: cost - sum over its visits of the task's dual. `duals` has one entry per task.
PricingResult price_routes(const PricingProblem& problem, const std::vector<std::vector<std::size_t>>& neighbourhoods,
                           const std::vector<double>& duals, const PricingLimits& limits);

// The route's cost when it keeps the problem's limits (as the pricer checks them) and uses no forbidden arc,
// else a negative value.
double route_cost_if_feasible(const PricingProblem& problem, const std::vector<std::size_t>& tasks);

}  // namespace rescueplan::exact::detail
