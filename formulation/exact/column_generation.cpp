#include "formulation/exact/column_generation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <vector>

#include "formulation/exact/bound_types.h"
#include "formulation/exact/labelling_pricer.h"
#include "formulation/exact/ng_growth.h"
#include "formulation/exact/pricing_slots.h"
#include "formulation/exact/route_master.h"
#include "formulation/exact/route_table.h"
#include "formulation/exact/serves_alone.h"

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using Clock = std::chrono::steady_clock;
using detail::PricingProblem;
using detail::RouteColumn;
using detail::RouteMaster;
using detail::TypeSlot;
using detail::every_task_servable;
using detail::route_limits;

struct Run {
  double bound = -inf;
  bool converged = false;
  bool certified_infeasible = false;  // the feasibility master: a Lagrangian value > 0
  bool lp_feasible = false;           // the feasibility master: artificial columns all at 0
  double lp_value = std::numeric_limits<double>::quiet_NaN();
  std::size_t iterations = 0, exact_rounds = 0, columns = 0, ng_growths = 0;
};

// Column generation on the master whose routes are those of `slots` (their limits), from the columns of
// `pool` that keep them and one single-task route per type and task. Every round priced exactly gives the
// Lagrangian value L(pi) = sum_i pi_i + sum_k U_k min(0, least reduced cost of a type-k route), a lower bound
// on the master without artificial columns for any duals pi (the task rows relaxed, the <= U_k rows kept);
// it is lowered by 1e-9 of the magnitude of its terms against rounding. With `feasibility`, routes cost
// nothing and the artificial columns 1: L(pi) > 0 then proves that no set of routes covers every task.
Run generate(const std::vector<TypeSlot>& slots, std::size_t n, bool feasibility, double artificial_cost,
             std::vector<std::vector<RouteColumn>>& pool, const ColumnGenerationOptions& o, Clock::time_point deadline) {
  Run run;
  RouteMaster master(n, route_limits(slots), artificial_cost);
  // This run's neighbourhoods, grown where its LP cycles, and the master's columns with their routes.
  std::vector<detail::Neighbourhoods> hoods;
  std::vector<std::vector<int>> places;
  struct Held {
    std::size_t slot;
    int lp_index;
    std::vector<std::size_t> tasks;
  };
  std::vector<Held> held;
  const auto add = [&](std::size_t k, const RouteColumn& c) {
    const int index = master.add(k, c);
    if (!detail::elementary(c.tasks)) held.push_back({k, index, c.tasks});  // only these can leave the master
  };
  for (std::size_t k = 0; k < slots.size(); ++k) {
    hoods.push_back(slots[k].neighbourhoods);
    places.push_back(detail::eligible_places(slots[k].problem.eligible, n));
    if (pool[k].empty())
      for (std::size_t t : slots[k].problem.eligible) pool[k].push_back({{t}, 0.0, 0.0});
    // The pool keeps routes that break this run's limits: a later, looser run may use them.
    for (RouteColumn c : pool[k]) {
      c.cost = detail::route_cost_if_feasible(slots[k].problem, c.tasks);
      if (c.cost >= 0.0) add(k, c);
    }
  }
  // At convergence: the cycles of the LP's routes join the neighbourhoods, the routes they now forbid leave
  // the master (a route the pricer still returns comes back as a new column). False when nothing grew.
  const std::size_t cap = std::min<std::size_t>(o.ng_max_size, 32);
  // Single-sortie routes only: a schedule's list of tasks does not show where it passes the base.
  bool single_sorties = true;
  for (const TypeSlot& slot : slots) single_sorties = single_sorties && slot.problem.sorties <= 1;
  const auto grow = [&] {
    if (cap <= o.ng_size || !single_sorties) return false;
    const double* x = master.primal();
    std::vector<bool> grown(slots.size(), false);
    for (const Held& h : held) {
      if (x[h.lp_index] <= 1e-6) continue;
      const std::size_t added = detail::forbid_cycles(hoods[h.slot], places[h.slot], h.tasks, cap);
      run.ng_growths += added;
      grown[h.slot] = grown[h.slot] || added > 0;
    }
    for (const Held& h : held)
      if (grown[h.slot] && !detail::ng_route_allowed(hoods[h.slot], places[h.slot], h.tasks))
        master.set_column_upper(h.lp_index, 0.0);
    return std::find(grown.begin(), grown.end(), true) != grown.end();
  };
  while (Clock::now() < deadline) {
    if (!master.solve()) break;  // no duals this round: the bound so far stands
    ++run.iterations;
    run.lp_value = master.value();
    if (feasibility && run.lp_value <= 1e-9) {
      run.lp_feasible = true;
      break;
    }
    const std::vector<double> duals = master.task_duals();
    double scale = 1.0;
    for (double y : duals) scale = std::max(scale, std::abs(y));
    detail::PricingLimits limits;
    limits.max_columns = o.max_columns_per_type;
    limits.max_labels = o.max_labels;
    limits.deadline = deadline;
    limits.labels_per_task = o.heuristic_labels_per_task;
    // A route improves the master when its reduced cost, the route-count dual included, is negative; below
    // CLP's dual tolerance it may already be in the master, so a margin above that avoids cycling.
    const auto set_threshold = [&](std::size_t k) { limits.column_below = std::min(0.0, master.count_dual(k)) - 1e-7 * scale; };
    std::vector<std::vector<RouteColumn>> found(slots.size());
    bool any = false;
    if (o.heuristic_pricing) {
      limits.exact = false;
      for (std::size_t k = 0; k < slots.size(); ++k) {
        set_threshold(k);
        found[k] = detail::price_routes(slots[k].problem, hoods[k], duals, limits).columns;
        any = any || !found[k].empty();
      }
    }
    if (!any) {
      limits.exact = true;
      double value = 0.0, magnitude = 1.0;
      for (double y : duals) {
        value += y;
        magnitude += std::abs(y);
      }
      // A type whose labelling a limit cuts still bounds its least reduced cost (labelling_pricer.h), so the
      // round's value stays valid; types after the deadline stop at their first labels, with such a bound.
      bool complete = true;
      for (std::size_t k = 0; k < slots.size(); ++k) {
        set_threshold(k);
        detail::PricingResult r = detail::price_routes(slots[k].problem, hoods[k], duals, limits);
        complete = complete && r.complete;
        value += slots[k].max_routes * r.min_reduced_cost;
        magnitude += slots[k].max_routes * std::abs(r.min_reduced_cost);
        found[k] = std::move(r.columns);
        any = any || !found[k].empty();
      }
      ++run.exact_rounds;
      run.bound = std::max(run.bound, value - 1e-9 * magnitude);
      if (feasibility && run.bound > 0.0) {
        run.certified_infeasible = true;
        break;
      }
      if (!any) {
        if (complete && !feasibility && grow()) continue;
        run.converged = complete;
        break;
      }
    }
    for (std::size_t k = 0; k < slots.size(); ++k)
      for (RouteColumn& c : found[k]) {
        add(k, c);
        ++run.columns;
        pool[k].push_back(std::move(c));
      }
  }
  return run;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The least sum of route costs over the master: route lengths, or (latency) each route's priority-weighted
// arrivals timed from 0.
ColumnGenerationResult cost_bound(const Instance& instance, const TravelMatrices& travel,
                                  const ColumnGenerationOptions& options, bool latency) {
  if (const std::string why = options.invalid_reason(); !why.empty())
    throw std::invalid_argument("column generation: " + why);
  const Clock::time_point start = Clock::now();
  ColumnGenerationResult result;
  const std::size_t n = instance.num_tasks();
  if (n == 0) {
    result.bound = result.lp_value = 0.0;
    result.converged = true;
    return result;
  }
  std::vector<TypeSlot> slots = detail::type_slots(instance, travel, options.ng_size, !latency);
  // Latency: a column is a vehicle's whole schedule (its sorties, turnarounds and ready time), at most one
  // per vehicle. Routes timed each from 0 would let every sortie leave at once, and with the fleets of the
  // mission scenarios (more sorties than tasks) the bound fell to the earliest arrivals.
  if (latency)
    for (TypeSlot& s : slots) {
      const VehicleType& type = instance.vehicle_types()[s.type];
      s.problem.latency_cost = true;
      s.problem.sorties = static_cast<std::size_t>(std::max(type.sorties, 1));
      s.problem.turnaround_s = type.turnaround_s;
      s.problem.start_s = type.ready_s;
      s.max_routes = std::min(static_cast<double>(type.count), static_cast<double>(n));
    }
  if (!every_task_servable(slots, n)) {
    result.bound = inf;
    result.converged = true;
    return result;
  }
  double artificial = detail::artificial_route_cost(slots, n);
  if (latency) {
    // Ten times the latency of serving every task alone by its dearest type, so that artificial columns
    // leave once real routes cover (the bound does not depend on it).
    double alone = 0.0;
    for (std::size_t t = 0; t < n; ++t) {
      double dearest = 0.0;
      for (const TypeSlot& s : slots) dearest = std::max(dearest, detail::route_cost_if_feasible(s.problem, {t}));
      alone += dearest;
    }
    artificial = 10.0 * alone + 1.0;
  }
  std::vector<std::vector<RouteColumn>> pool(slots.size());
  const Run run = generate(slots, n, false, artificial, pool,
                           options, start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit_s)));
  result.bound = run.bound;
  result.lp_value = run.lp_value;
  result.converged = run.converged;
  result.iterations = run.iterations;
  result.exact_rounds = run.exact_rounds;
  result.columns = run.columns;
  result.ng_growths = run.ng_growths;
  result.runtime_s = seconds_since(start);
  return result;
}

}  // namespace

ColumnGenerationResult column_generation_distance_bound(const Instance& instance, const TravelMatrices& travel,
                                                        const ColumnGenerationOptions& options) {
  return cost_bound(instance, travel, options, false);
}

ColumnGenerationResult column_generation_latency_bound(const Instance& instance, const TravelMatrices& travel,
                                                       const ColumnGenerationOptions& options) {
  return cost_bound(instance, travel, options, true);
}

ColumnGenerationResult column_generation_makespan_bound(const Instance& instance, const TravelMatrices& travel,
                                                        const ColumnGenerationOptions& options, double proven_lower,
                                                        double upper_bound) {
  if (const std::string why = options.invalid_reason(); !why.empty())
    throw std::invalid_argument("column generation: " + why);
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit_s));
  ColumnGenerationResult result;
  const std::size_t n = instance.num_tasks();
  result.bound = std::max(0.0, proven_lower);
  if (n == 0 || !std::isfinite(result.bound)) return result;
  std::vector<TypeSlot> slots = detail::type_slots(instance, travel, options.ng_size, false);
  if (!every_task_servable(slots, n)) {
    result.bound = inf;
    return result;
  }
  std::vector<std::vector<RouteColumn>> pool(slots.size());
  // Whether routes of duration <= limit are proven unable to cover the tasks (then every plan's makespan
  // exceeds the limit: each sortie lasts no longer than its vehicle's whole mission).
  const auto infeasible_below = [&](double limit) {
    for (TypeSlot& s : slots) s.problem.duration_limit_s = limit;
    const Run run = generate(slots, n, true, 1.0, pool, options, deadline);
    ++result.lp_checks;
    result.iterations += run.iterations;
    result.exact_rounds += run.exact_rounds;
    result.columns += run.columns;
    return run.certified_infeasible;
  };
  double lo = result.bound, hi = upper_bound;
  if (!std::isfinite(hi)) {
    // No plan known: double from the proven bound until a limit is not proven infeasible.
    double limit = std::max(lo, 1e-6) * 2.0;
    for (int step = 0; step < 60 && Clock::now() < deadline; ++step, limit *= 2.0) {
      if (!infeasible_below(limit)) {
        hi = limit;
        break;
      }
      lo = limit;
    }
  }
  while (std::isfinite(hi) && hi - lo > 1e-6 * hi && Clock::now() < deadline) {
    const double mid = lo + (hi - lo) / 2.0;
    if (infeasible_below(mid))
      lo = mid;
    else
      hi = mid;
  }
  result.bound = lo;
  result.converged = std::isfinite(hi) && hi - lo <= 1e-6 * hi;
  result.runtime_s = seconds_since(start);
  return result;
}

double enumerated_master_lp(const Instance& instance, const TravelMatrices& travel) {
  const RouteTable table(instance, travel);
  const std::size_t n = table.num_tasks();
  if (n == 0) return 0.0;
  std::vector<TypeSlot> rows;
  for (const TypeRoutes& type : table.types()) {
    const VehicleType& t = instance.vehicle_types()[type.type];
    TypeSlot s;
    s.max_routes = std::min(static_cast<double>(t.count) * t.sorties, static_cast<double>(n));
    rows.push_back(std::move(s));
  }
  // Artificial columns a thousand times dearer than covering every task by single-task routes of every type
  // (above any LP solution's cost): the LP is infeasible exactly when one stays in the optimum.
  double artificial = 1.0;
  for (const TypeRoutes& type : table.types())
    for (std::size_t t = 0; t < n; ++t)
      if (std::isfinite(type.length_m[std::size_t{1} << t])) artificial += type.length_m[std::size_t{1} << t];
  artificial *= 1000.0;
  RouteMaster master(n, route_limits(rows), artificial);
  for (std::size_t slot = 0; slot < table.types().size(); ++slot) {
    const TypeRoutes& type = table.types()[slot];
    for (std::size_t s = 1; s < type.length_m.size(); ++s) {
      if (!std::isfinite(type.length_m[s])) continue;
      RouteColumn c;
      for (std::size_t t = 0; t < n; ++t)
        if (s >> t & 1) c.tasks.push_back(t);
      c.cost = type.length_m[s];
      master.add(slot, c);
    }
  }
  if (!master.solve()) throw std::runtime_error("enumerated master: CLP did not solve the LP");
  return master.artificial_use() > 1e-7 ? inf : master.value();
}

}  // namespace rescueplan::exact
