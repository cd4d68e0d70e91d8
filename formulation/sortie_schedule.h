#pragma once
// When one vehicle reaches each of its tasks, and how its ordered tasks are best cut into sorties: the
// timing rule of docs/formats.md ("Medical mission fields") by a travel matrix. Shared by every method, exact
// or heuristic, and by the plan builder, so that all of them time a route the same way.
//
// A vehicle leaves the base at its type's ready time (0 in a scenario), drives at its cruise speed, spends each task's service time there, and
// between two sorties spends its type's turnaround at the base. Range and payload hold for each sortie.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/instance.h"
#include "formulation/objective.h"

namespace rescueplan {

struct SortieSchedule {
  std::vector<std::size_t> sortie_sizes;  // tasks per sortie, in order; they sum to the route's tasks
  std::vector<double> arrivals_s;         // one per task, in visiting order
  double distance_m = 0.0;                // all sorties
  double duration_s = 0.0;                // back at the base after the last sortie, turnarounds included
  double weighted_latency_s = 0.0;        // sum of priority x arrival
  int late_tasks = 0;                     // arrivals after their task's deadline (within_limit)
  double max_sortie_distance_m = 0.0;
  double max_sortie_load_kg = 0.0;
};

// The schedule of `tasks` (0-based task indices, matrix index task + 1) cut into sorties of the given
// sizes, which must sum to tasks.size(); an empty `sortie_sizes` means one sortie. Limits are not checked.
SortieSchedule schedule_sorties(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                                std::span<const std::size_t> tasks, std::span<const std::size_t> sortie_sizes = {});

// The same into `out`, whose vectors are reused.
void schedule_sorties(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                      std::span<const std::size_t> tasks, std::span<const std::size_t> sortie_sizes, SortieSchedule& out);

// Whether a schedule keeps the type's range and payload in every sortie, its sortie count, and every deadline;
// the first broken rule in words, or nothing.
std::optional<std::string> schedule_violation(const Instance& instance, const VehicleType& type,
                                              const SortieSchedule& s);

// Whether schedule_violation finds nothing, without putting it in words.
bool keeps_limits(const VehicleType& type, const SortieSchedule& s);

// The key best_sortie_cut ranks routes by, lexicographically (smaller is better): the route's objective,
// then duration (or distance, under the makespan objective).
std::pair<double, double> route_rank(const SortieSchedule& s, Objective objective);

// What one route contributes to an objective: duration (makespan), distance, or weighted latency.
double route_objective(const SortieSchedule& s, Objective objective);

// The best cut of `tasks`, visited in this order, into at most type.sorties sorties, each within range and
// payload, reaching every task by its deadline; nothing when no cut does. "Best" minimises the route's
// objective (duration for makespan, then distance; distance, then duration; weighted latency, then duration).
//
// Exact: a shortest-path over cut points with labels (finish time, secondary cost) kept Pareto-optimal per
// (tasks served, sorties used). A later finish never helps what follows (deadlines, later arrivals), so a
// label dominated in both is never needed. Without deadlines one label per state suffices. With a single
// sortie allowed the route is evaluated as it is, without the search.
std::optional<SortieSchedule> best_sortie_cut(const Instance& instance, const VehicleType& type,
                                              const DistanceMatrix& m, std::span<const std::size_t> tasks,
                                              Objective objective);

}  // namespace rescueplan
