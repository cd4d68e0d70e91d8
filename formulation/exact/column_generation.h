#pragma once
// Lower bounds of any size by column generation: the set-partitioning master (one column per route of a
// vehicle type, every task covered once, at most min(count x sorties, tasks) routes of each type) solved
// on CLP, its columns priced by labelling over ng-routes (labelling_pricer.h). What is proven, and why the
// bound stays valid when a time limit cuts the run: docs/exact.md, "Column generation".

#include <cstddef>
#include <limits>
#include <string>

#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

struct ColumnGenerationOptions {
  double time_limit_s = 10.0;  // wall time of the whole bound; the best bound proven by then is returned
  std::size_t ng_size = 8;     // ng-neighbourhoods: each task and its ng_size - 1 nearest (1..32)
  // Where the converged LP uses routes with cycles, the neighbourhoods grow to forbid them, up to this many
  // tasks (ng_size..32; ng_size: off), and the master is priced again (ng_growth.h).
  std::size_t ng_max_size = 12;
  bool heuristic_pricing = true;  // price with few labels first, exactly only when that finds nothing
  std::size_t heuristic_labels_per_task = 4;
  std::size_t max_columns_per_type = 30;  // routes added per type and round
  std::size_t max_labels = 3'000'000;     // an exact pricing run beyond it proves nothing that round

  std::string invalid_reason() const;  // empty when valid
};

struct ColumnGenerationResult {
  // A valid lower bound: the best Lagrangian value of a round priced exactly (+infinity proves the instance
  // infeasible); -infinity when no round was priced exactly within the limits.
  double bound = -std::numeric_limits<double>::infinity();
  double lp_value = std::numeric_limits<double>::quiet_NaN();  // the last restricted master's value
  bool converged = false;  // exact pricing found no improving route: the bound is the master's LP optimum
  std::size_t iterations = 0;     // master solves
  std::size_t exact_rounds = 0;   // rounds priced exactly (each gives a bound)
  std::size_t columns = 0;        // routes generated
  std::size_t ng_growths = 0;     // tasks added to ng-neighbourhoods
  std::size_t lp_checks = 0;      // makespan: duration limits tried by the bisection
  double runtime_s = 0.0;

  std::string summary() const;  // one line
};

// The total distance: min sum of route lengths over the master.
ColumnGenerationResult column_generation_distance_bound(const Instance& instance, const TravelMatrices& travel,
                                                        const ColumnGenerationOptions& options);

// The weighted latency (sum of priority x arrival): min sum over a master whose columns are whole vehicle
// schedules (up to the type's sorties, each with its turnaround, from the type's ready time; at most one per
// vehicle) of their latencies. Every plan's vehicles fly such schedules, so this is a lower bound under the
// whole mission model (deadlines included: they only remove schedules).
ColumnGenerationResult column_generation_latency_bound(const Instance& instance, const TravelMatrices& travel,
                                                       const ColumnGenerationOptions& options);

// The makespan: the largest duration limit T for which the master with routes of duration <= T is proven
// LP-infeasible (so every plan has a longer route), found by bisection from `proven_lower` (a valid bound,
// returned if nothing better is proven) towards `upper_bound` (a plan's makespan, or +infinity).
ColumnGenerationResult column_generation_makespan_bound(const Instance& instance, const TravelMatrices& travel,
                                                        const ColumnGenerationOptions& options, double proven_lower,
                                                        double upper_bound);

// The distance master's LP optimum with every elementary route enumerated (the route table; at most
// held_karp_max_tasks tasks) and solved by CLP at once: what column generation with ng-neighbourhoods of all
// tasks must reach. +infinity when that LP is infeasible.
double enumerated_master_lp(const Instance& instance, const TravelMatrices& travel);

}  // namespace rescueplan::exact
