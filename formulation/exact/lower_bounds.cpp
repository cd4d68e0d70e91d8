#include "formulation/exact/lower_bounds.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "formulation/exact/assignment_bound.h"
#include "formulation/exact/bound_types.h"
#include "formulation/exact/column_generation.h"
#include "formulation/exact/distinct_vehicles_bound.h"
#include "formulation/exact/held_karp.h"
#include "formulation/exact/latency_bound.h"
#include "formulation/exact/serves_alone.h"
#include "formulation/exact/set_partitioning_bound.h"
#include "formulation/exact/sortie_workload_bound.h"
#include "formulation/exact/walk_bound.h"

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using detail::TypeData;

bool past(const std::optional<std::chrono::steady_clock::time_point>& deadline) {
  return deadline && std::chrono::steady_clock::now() >= *deadline;
}

// The best of the bounds computed; none (NaN) when a deadline left none.
LowerBoundReport& with_best(LowerBoundReport& report) {
  if (report.bounds.empty()) {
    report.best = {std::numeric_limits<double>::quiet_NaN(), "none: stopped by the time limit"};
    return report;
  }
  report.best = report.bounds.front();
  for (const LowerBound& b : report.bounds)
    if (b.value > report.best.value) report.best = b;
  return report;
}

// Shortest distances from node 0 (the base) to every node, or from every node to it (`to_base`), by
// Dijkstra on the dense matrix in O(n^2): exactly row (or column) 0 of the matrix closed under shortest
// paths, without the O(n^3) closure.
std::vector<double> base_distances(const DistanceMatrix& m, bool to_base) {
  const std::size_t n = m.size();
  std::vector<double> d(n, inf);
  std::vector<char> done(n, 0);
  if (n == 0) return d;
  d[0] = 0.0;
  for (std::size_t step = 0; step < n; ++step) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && (u == n || d[i] < d[u])) u = i;
    if (d[u] == inf) break;
    done[u] = 1;
    for (std::size_t v = 0; v < n; ++v)
      if (!done[v]) d[v] = std::min(d[v], d[u] + (to_base ? m(v, u) : m(u, v)));
  }
  return d;
}

// The bounds that need no more of the closed matrix than its distances to and from the base, for a run
// whose deadline stopped the closure: round trip and workload (makespan), cheapest entry (distance), as in
// lower_bounds. The least entry into a task over all nodes is the same in the raw and the closed matrix
// (a shortest path into t ends with one edge into t), so the raw matrix gives it.
void base_only_bounds(const Instance& instance, const TravelMatrices& travel, Objective objective,
                      std::vector<LowerBound>& bounds) {
  if (objective == Objective::latency) return;
  const std::size_t n = instance.num_tasks();
  const auto& tasks = instance.tasks();
  struct Slot {
    const VehicleType* type;
    const DistanceMatrix* m;
    std::vector<double> from, to;
  };
  std::vector<Slot> slots;
  int fleet = 0;
  for (const VehicleType& type : instance.vehicle_types())
    if (type.count > 0) {
      const DistanceMatrix& m = travel.of(type.kind);
      slots.push_back({&type, &m, base_distances(m, false), base_distances(m, true)});
      fleet += type.count;
    }
  const auto eligible = [&](const Slot& s, std::size_t t) {
    const double trip = s.from[t + 1] + s.to[t + 1];
    return tasks[t].demand_kg <= s.type->payload_kg && std::isfinite(trip) && trip <= s.type->range_m;
  };
  const auto least_entry = [&](const Slot& s, std::size_t t) {
    double entry = inf;
    for (std::size_t i = 0; i <= n; ++i)
      if (i != t + 1) entry = std::min(entry, (*s.m)(i, t + 1));
    return entry;
  };
  if (objective == Objective::makespan) {
    double round_trip = 0.0, work = 0.0;
    for (std::size_t t = 0; t < n; ++t) {
      double trip = inf, entry = inf;
      for (const Slot& s : slots) {
        if (!eligible(s, t)) continue;
        trip = std::min(trip, (s.from[t + 1] + s.to[t + 1]) / s.type->speed_mps);
        entry = std::min(entry, least_entry(s, t) / s.type->speed_mps);
      }
      round_trip = std::max(round_trip, trip + tasks[t].service_time_s);
      work += entry + tasks[t].service_time_s;
    }
    bounds.push_back({round_trip * (1.0 - 1e-12), "round-trip"});
    bounds.push_back({n == 0 ? 0.0 : work / fleet * (1.0 - 1e-12), "workload"});
  } else {
    double entries = 0.0, home = n == 0 ? 0.0 : inf;
    for (std::size_t t = 0; t < n; ++t) {
      double entry = inf;
      for (const Slot& s : slots) {
        if (!eligible(s, t)) continue;
        entry = std::min(entry, least_entry(s, t));
        home = std::min(home, s.to[t + 1]);
      }
      entries += entry;
    }
    bounds.push_back({entries + home, "cheapest-entry"});
  }
}

}  // namespace

std::string LowerBoundOptions::invalid_reason() const {
  if (max_enumerated_tasks > held_karp_max_tasks)
    return fmt::format("max_enumerated_tasks {} exceeds {}", max_enumerated_tasks, held_karp_max_tasks);
  if (std::isnan(upper_bound)) return "upper_bound is not a number";
  if (!(column_generation_time_limit_s >= 0.0))
    return fmt::format("column_generation_time_limit_s must be >= 0, got {}", column_generation_time_limit_s);
  return {};
}

LowerBoundReport lower_bounds(const Instance& instance, const TravelMatrices& travel, const LowerBoundOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("lower bounds: " + why);
  const std::size_t n = instance.num_tasks();
  const auto& tasks = instance.tasks();
  LowerBoundReport report;
  const auto add = [&report](double value, std::string name) { report.bounds.push_back({value, std::move(name)}); };
  // Whether the deadline has passed, noted in the report: the caller then omits what is left.
  const auto stop = [&] { return report.stopped_by_deadline = report.stopped_by_deadline || past(options.deadline); };

  // Per type: its matrix closed under shortest paths; which tasks it could serve on a route of its own.
  std::vector<std::size_t> types;
  std::vector<DistanceMatrix> closed;
  for (std::size_t k = 0; k < instance.vehicle_types().size(); ++k)
    if (instance.vehicle_types()[k].count > 0) {
      types.push_back(k);
      closed.push_back(travel.of(instance.vehicle_types()[k].kind));
      if (!detail::close_under_shortest_paths(closed.back(), options.deadline)) {
        // The bounds the base's shortest distances give still hold; the others are left out.
        report.stopped_by_deadline = true;
        base_only_bounds(instance, travel, options.objective, report.bounds);
        return with_best(report);
      }
    }
  const auto eligible = [&](std::size_t slot, std::size_t t) {
    const VehicleType& type = instance.vehicle_types()[types[slot]];
    return detail::serves_alone(closed[slot], type.payload_kg, type.range_m, tasks[t], t);
  };

  const auto type_data = [&] {
    std::vector<TypeData> data;
    for (std::size_t slot = 0; slot < types.size(); ++slot) data.push_back({&instance.vehicle_types()[types[slot]], closed[slot]});
    return data;
  };

  if (options.objective == Objective::makespan) {
    // Round trip: the route through t is at least the shortest round trip of a type able to serve t.
    // Workload: every task is entered once, by the vehicle that serves it; the busiest vehicle works at
    // least the average of the least entry time plus service.
    double round_trip = 0.0, work = 0.0;
    int fleet = 0;
    for (std::size_t slot = 0; slot < types.size(); ++slot) fleet += instance.vehicle_types()[types[slot]].count;
    for (std::size_t t = 0; t < n; ++t) {
      double trip = inf, entry = inf;
      for (std::size_t slot = 0; slot < types.size(); ++slot) {
        if (!eligible(slot, t)) continue;
        const double speed = instance.vehicle_types()[types[slot]].speed_mps;
        trip = std::min(trip, (closed[slot](0, t + 1) + closed[slot](t + 1, 0)) / speed);
        for (std::size_t i = 0; i <= n; ++i)
          if (i != t + 1) entry = std::min(entry, closed[slot](i, t + 1) / speed);
      }
      round_trip = std::max(round_trip, trip + tasks[t].service_time_s);
      work += entry + tasks[t].service_time_s;
    }
    // Lowered by 1e-12 relative: the evaluator times a route leg by leg, which may round above these sums.
    round_trip *= 1.0 - 1e-12;
    add(round_trip, "round-trip");
    add(n == 0 ? 0.0 : work / fleet * (1.0 - 1e-12), "workload");
    if (!stop()) add(detail::distinct_vehicles_bound(type_data(), tasks, round_trip), "distinct-vehicles");
    if (!stop()) add(detail::sortie_workload_bound(type_data(), tasks), "sortie workload");
  } else if (options.objective == Objective::latency) {
    add(detail::earliest_arrival_bound(type_data(), tasks), "earliest arrival");
    if (!stop()) add(detail::positional_latency_bound(type_data(), tasks), "positional assignment (Hungarian, dual)");
  } else {
    // Cheapest entry: every task is entered once and the base at least once, by some eligible type.
    double entries = 0.0, home = n == 0 ? 0.0 : inf;
    for (std::size_t t = 0; t < n; ++t) {
      double entry = inf;
      for (std::size_t slot = 0; slot < types.size(); ++slot) {
        if (!eligible(slot, t)) continue;
        for (std::size_t i = 0; i <= n; ++i)
          if (i != t + 1) entry = std::min(entry, closed[slot](i, t + 1));
        home = std::min(home, closed[slot](t + 1, 0));
      }
      entries += entry;
    }
    add(entries + home, "cheapest-entry");
    if (stop()) return with_best(report);
    add(detail::assignment_bound(type_data(), tasks), "assignment (Hungarian, dual)");
    if (stop()) return with_best(report);
    std::vector<detail::WalkType> walk_types;
    for (std::size_t slot = 0; slot < types.size(); ++slot) {
      const VehicleType& type = instance.vehicle_types()[types[slot]];
      // Routes are sorties: a vehicle may fly its type's sorties.
      walk_types.push_back({&closed[slot], type.payload_kg, type.range_m, type.count * type.sorties});
    }
    const double floor = std::max(report.bounds[0].value, report.bounds[1].value);
    const double walk =
        detail::walk_lagrangian_bound(walk_types, tasks, std::isfinite(floor) ? floor : 0.0, options.upper_bound, options.deadline);
    if (past(options.deadline)) report.stopped_by_deadline = true;  // its value so far is still valid
    if (std::isfinite(walk)) add(walk, "walk relaxation (Lagrangian)");  // -inf: stopped before its first value
  }

  // The set-partitioning LP is a makespan or distance bound: latency has none.
  if (n > 0 && n <= options.max_enumerated_tasks && options.objective != Objective::latency && !stop()) {
    const double cheap = std::max(report.bounds[0].value, report.bounds[1].value);
    add(detail::set_partitioning_bound(instance, travel, options.objective, cheap, options.upper_bound),
        "set-partitioning LP (Ipopt, Lagrangian dual)");
  }
  if (options.column_generation_time_limit_s > 0.0 && !stop()) {
    ColumnGenerationOptions cg;
    cg.time_limit_s = options.column_generation_time_limit_s;
    if (options.deadline) {
      // Its own limit holds what it proves by then valid (column_generation.h): the time left is such a limit.
      const double left = std::chrono::duration<double>(*options.deadline - std::chrono::steady_clock::now()).count();
      cg.time_limit_s = std::max(std::min(cg.time_limit_s, left), 1e-3);
    }
    double proven = 0.0;
    for (const LowerBound& b : report.bounds) proven = std::max(proven, b.value);
    const ColumnGenerationResult r =
        options.objective == Objective::distance  ? column_generation_distance_bound(instance, travel, cg)
        : options.objective == Objective::latency ? column_generation_latency_bound(instance, travel, cg)
                                                  : column_generation_makespan_bound(instance, travel, cg, proven, options.upper_bound);
    // Without a round priced exactly nothing is proven: the row is left out rather than shown as 0.
    // Early in the run the Lagrangian bound can be below 0, which no plan's distance, makespan or latency is;
    // the row then reads 0, the weakest true bound, rather than a negative number.
    if (r.bound > -inf) add(std::max(r.bound, 0.0), "column-generation");
  }
  report.best = report.bounds.front();
  for (const LowerBound& b : report.bounds)
    if (b.value > report.best.value) report.best = b;
  return report;
}

}  // namespace rescueplan::exact
