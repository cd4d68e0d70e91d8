#include "formulation/exact/exact_dp.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "formulation/exact/held_karp.h"
#include "formulation/exact/route_table.h"
#include "formulation/exact/vehicle_plans.h"

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::uint8_t no_cover = 0xff;

// The lexicographic key of a partial solution: (total distance, makespan). Joining two disjoint parts adds
// distances and takes the larger makespan; that join is monotone in the key, so the DP is exact for it.
struct Key {
  double distance = inf;
  double makespan = inf;
};
bool operator<(const Key& a, const Key& b) {
  return a.distance < b.distance || (a.distance == b.distance && a.makespan < b.makespan);
}
// Tolerant: distances within `tie` (relative) of each other count as equal and the makespan decides. Release
// times make such ties common (a task served at its release adds the same latency whichever vehicle serves
// it, summed in another order), which the exact comparison would break by the rounding. A template
// parameter, so that without releases the inner loops are the exact comparison alone, as fast as they were.
template <bool Tolerant>
bool before(const Key& a, const Key& b, double tie) {
  if constexpr (Tolerant) {
    const double tol = tie * std::max(1.0, std::abs(b.distance));
    return a.distance < b.distance - tol || (a.distance <= b.distance + tol && a.makespan < b.makespan);
  } else {
    (void)tie;
    return a < b;
  }
}
Key join(const Key& a, const Key& b) { return {a.distance + b.distance, std::max(a.makespan, b.makespan)}; }

// routes[c * full + s]: the best way to serve exactly s with at most c routes of one type, each of duration
// at most `limit`; choice: the route that holds the lowest task of s.
struct TypeTable {
  std::vector<Key> best;
  std::vector<TaskMask> choice;
};

template <bool Tolerant>
TypeTable best_partitions(const TypeRoutes& type, std::size_t full, double limit, double tie) {
  const std::size_t levels = static_cast<std::size_t>(type.max_routes) + 1;
  TypeTable table{std::vector<Key>(levels * full), std::vector<TaskMask>(levels * full, 0)};
  for (std::size_t c = 0; c < levels; ++c) table.best[c * full] = {0.0, 0.0};
  for (std::size_t c = 1; c < levels; ++c) {
    const Key* prev = &table.best[(c - 1) * full];
    Key* cur = &table.best[c * full];
    TaskMask* choice = &table.choice[c * full];
    for (std::size_t s = 1; s < full; ++s) {
      const std::size_t low = s & (~s + 1);
      const std::size_t rest = s ^ low;
      // Every subset r of s that contains its lowest task: each partition is met once, in one order.
      for (std::size_t sub = rest;; sub = (sub - 1) & rest) {
        const std::size_t r = sub | low;
        if (type.duration_s[r] <= limit && prev[s ^ r].distance < inf) {
          const Key k = join({type.length_m[r], type.duration_s[r]}, prev[s ^ r]);
          if (before<Tolerant>(k, cur[s], tie)) {
            cur[s] = k;
            choice[s] = static_cast<TaskMask>(r);
          }
        }
        if (sub == 0) break;
      }
    }
  }
  return table;
}

// The fewest routes of one type, each of duration at most `limit`, that partition each subset.
std::vector<std::uint8_t> fewest_routes(const TypeRoutes& type, std::size_t full, double limit) {
  std::vector<std::uint8_t> fewest(full, no_cover);
  fewest[0] = 0;
  for (std::size_t s = 1; s < full; ++s) {
    const std::size_t low = s & (~s + 1);
    const std::size_t rest = s ^ low;
    std::uint8_t best = no_cover;
    for (std::size_t sub = rest;; sub = (sub - 1) & rest) {
      const std::size_t r = sub | low;
      if (type.duration_s[r] <= limit && fewest[s ^ r] < best - 1) best = static_cast<std::uint8_t>(fewest[s ^ r] + 1);
      if (sub == 0) break;
    }
    fewest[s] = best;
  }
  return fewest;
}

// Can the fleet serve every task with routes of duration at most `limit`?
bool coverable(const std::vector<TypeRoutes>& types, std::size_t n, double limit) {
  const std::size_t full = std::size_t{1} << n;
  const std::size_t all = full - 1;
  // ok[s]: the types seen so far can serve exactly s within their counts.
  std::vector<char> ok(full, 0);
  for (std::size_t k = 0; k < types.size(); ++k) {
    const auto fewest = fewest_routes(types[k], full, limit);
    const auto fits = [&](std::size_t s) { return fewest[s] <= types[k].max_routes; };
    if (k == 0) {
      for (std::size_t s = 0; s < full; ++s) ok[s] = fits(s);
      continue;
    }
    const bool last = k + 1 == types.size();
    std::vector<char> next(full, 0);
    for (std::size_t s = last ? all : 0; s < full; ++s)
      for (std::size_t sub = s;; sub = (sub - 1) & s) {
        if (ok[sub] && fits(s ^ sub)) {
          next[s] = 1;
          break;
        }
        if (sub == 0) break;
      }
    ok.swap(next);
  }
  return !types.empty() && ok[all];
}

struct Partition {
  Key key;
  std::vector<std::vector<TaskMask>> routes;  // by type slot
};

// The lexicographically least (distance, makespan) partition with route durations at most `limit`, distances
// within `tie` (relative) counted as equal (0: exact).
template <bool Tolerant = false>
Partition best_partition(const std::vector<TypeRoutes>& types, std::size_t n, double limit, double tie = 0.0) {
  const std::size_t full = std::size_t{1} << n;
  const std::size_t all = full - 1;
  std::vector<TypeTable> tables;
  std::vector<Key> best;                    // best[s]: types 0..k serve exactly s
  std::vector<std::vector<TaskMask>> split;  // split[k][s]: the part of s left to types before k
  for (std::size_t k = 0; k < types.size(); ++k) {
    tables.push_back(best_partitions<Tolerant>(types[k], full, limit, tie));
    const Key* mine = &tables[k].best[static_cast<std::size_t>(types[k].max_routes) * full];
    split.emplace_back();
    if (k == 0) {
      best.assign(mine, mine + full);
      continue;
    }
    const bool last = k + 1 == types.size();
    std::vector<Key> next(full);
    split[k].assign(full, 0);
    for (std::size_t s = last ? all : 0; s < full; ++s)
      for (std::size_t sub = s;; sub = (sub - 1) & s) {
        if (best[sub].distance < inf && mine[s ^ sub].distance < inf) {
          const Key key = join(best[sub], mine[s ^ sub]);
          if (before<Tolerant>(key, next[s], tie)) {
            next[s] = key;
            split[k][s] = static_cast<TaskMask>(sub);
          }
        }
        if (sub == 0) break;
      }
    best.swap(next);
  }
  Partition result;
  result.key = types.empty() ? Key{} : best[all];
  if (result.key.distance == inf) return result;
  result.routes.resize(types.size());
  std::size_t s = all;
  for (std::size_t k = types.size(); k-- > 0;) {
    std::size_t mine = k == 0 ? s : s ^ split[k][s];
    if (k > 0) s = split[k][s];
    for (std::size_t c = static_cast<std::size_t>(types[k].max_routes); mine != 0; --c) {
      const TaskMask r = tables[k].choice[c * full + mine];
      result.routes[k].push_back(r);
      mine ^= r;
    }
  }
  return result;
}

std::string infeasibility_reason(const Instance& instance, const RouteTable& table) {
  for (std::size_t t = 0; t < instance.num_tasks(); ++t) {
    if (table.servable() >> t & 1) continue;
    // Instance already refuses a demand beyond every payload: what is left is range (or unreachability).
    return fmt::format("no vehicle can serve {}: no route through it within payload and range",
                       instance.tasks()[t].id);
  }
  std::string fleet;
  for (const TypeRoutes& type : table.types())
    fleet += fmt::format("{}{} {}", fleet.empty() ? "" : " and ", instance.vehicle_types()[type.type].count,
                         instance.vehicle_types()[type.type].name);
  return fmt::format("the fleet ({}) cannot serve every task: no partition into its routes respects payload and range",
                     fleet.empty() ? "no vehicles" : fleet);
}

// The mission model's reasons: the same two cases, with deadlines and sorties named.
std::string mission_infeasibility_reason(const Instance& instance, const VehiclePlans& plans) {
  for (std::size_t t = 0; t < instance.num_tasks(); ++t) {
    if (plans.servable() >> t & 1) continue;
    const Task& task = instance.tasks()[t];
    return task.has_deadline()
               ? fmt::format("no vehicle can serve {}: no sortie through it within payload and range reaches it by "
                             "its deadline {:g} s", task.id, task.deadline_s)
               : fmt::format("no vehicle can serve {}: no sortie through it within payload and range", task.id);
  }
  std::string fleet;
  for (const TypePlans& type : plans.types()) {
    const VehicleType& t = instance.vehicle_types()[type.type];
    fleet += fmt::format("{}{} {} ({} sortie{} each)", fleet.empty() ? "" : " and ", t.count, t.name, t.sorties,
                         t.sorties == 1 ? "" : "s");
  }
  return fmt::format("the fleet ({}) cannot serve every task: no partition into its vehicles' sorties respects "
                     "payload, range{}", fleet.empty() ? "no vehicles" : fleet,
                     instance.has_deadlines() ? " and the deadlines" : "");
}

// Per type, each subset's best plan of duration at most `limit` (least cost, then least duration), as the
// partition DP's columns; `chosen[slot][s]` is that plan's index in plans.types()[slot].plans[s].
std::vector<TypeRoutes> columns_at(const VehiclePlans& plans, double limit, std::vector<std::vector<std::size_t>>& chosen) {
  std::vector<TypeRoutes> columns;
  chosen.assign(plans.types().size(), {});
  for (std::size_t slot = 0; slot < plans.types().size(); ++slot) {
    const TypePlans& type = plans.types()[slot];
    TypeRoutes c;
    c.type = type.type;
    c.max_routes = type.max_vehicles;
    c.length_m.assign(type.plans.size(), inf);
    c.duration_s.assign(type.plans.size(), inf);
    chosen[slot].assign(type.plans.size(), 0);
    for (std::size_t s = 0; s < type.plans.size(); ++s)
      for (std::size_t i = 0; i < type.plans[s].size(); ++i) {
        const VehiclePlan& p = type.plans[s][i];
        if (!(p.duration_s <= limit)) continue;
        if (p.cost < c.length_m[s] || (p.cost == c.length_m[s] && p.duration_s < c.duration_s[s])) {
          c.length_m[s] = p.cost;
          c.duration_s[s] = p.duration_s;
          chosen[slot][s] = i;
        }
      }
    columns.push_back(std::move(c));
  }
  return columns;
}

// Sorties, deadlines or latency (docs/exact.md, "Sorties, deadlines and latency"): per type the best
// single-vehicle plans of every subset (vehicle_plans.h), then the same partition DP as the paper model's
// with a vehicle's whole plan as its column: min-max of durations for makespan (bisection), min-sum of
// distance or of weighted latency otherwise, the other objective breaking ties as in the paper model.
void solve_mission(const Instance& instance, const TravelMatrices& travel, Objective objective, SolveResult& result,
                   PlanStatus& status, std::string& reason) {
  const std::size_t n = instance.num_tasks();
  const VehiclePlans plans(instance, travel, objective);
  const TaskMask all = static_cast<TaskMask>((std::size_t{1} << n) - 1);
  status = PlanStatus::infeasible;
  reason = mission_infeasibility_reason(instance, plans);
  if (plans.servable() != all) return;
  double limit = inf;
  std::vector<std::vector<std::size_t>> chosen;
  if (objective == Objective::makespan && n > 0) {
    std::vector<double> candidates;
    for (const TypePlans& type : plans.types())
      for (std::size_t s = 1; s < type.plans.size(); ++s)
        for (const VehiclePlan& p : type.plans[s]) candidates.push_back(p.duration_s);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    // Coverage at T asks only whether each subset has a plan of duration <= T: its fastest, the front's first.
    std::vector<TypeRoutes> shortest = columns_at(plans, inf, chosen);
    for (std::size_t slot = 0; slot < shortest.size(); ++slot)
      for (std::size_t s = 0; s < shortest[slot].duration_s.size(); ++s) {
        const auto& front = plans.types()[slot].plans[s];
        shortest[slot].duration_s[s] = front.empty() ? inf : front.front().duration_s;
      }
    if (!coverable(shortest, n, candidates.back())) return;
    std::size_t lo = 0, hi = candidates.size() - 1;  // invariant: coverable at candidates[hi]
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (coverable(shortest, n, candidates[mid]))
        hi = mid;
      else
        lo = mid + 1;
    }
    limit = candidates[hi];
  }
  const std::vector<TypeRoutes> columns = columns_at(plans, limit, chosen);
  const Partition best = instance.has_release_times() ? best_partition<true>(columns, n, limit, 1e-12)
                                                      : best_partition(columns, n, limit);
  if (best.key.distance == inf) return;
  result.assignment.sortie_sizes.assign(instance.vehicles().size(), {});
  for (std::size_t slot = 0; slot < columns.size(); ++slot) {
    const TypePlans& type = plans.types()[slot];
    const bool single = instance.vehicle_types()[type.type].sorties == 1;
    std::size_t next = 0;
    for (TaskMask r : best.routes[slot]) {
      while (instance.vehicles()[next].type != type.type) ++next;
      std::vector<std::size_t> sizes;
      plans.read_back(slot, type.plans[r][chosen[slot][r]], result.assignment.routes[next], sizes);
      if (!single) result.assignment.sortie_sizes[next] = std::move(sizes);
      ++next;
    }
  }
  status = PlanStatus::optimal;
  reason.clear();
}

}  // namespace

std::string ExactDpOptions::invalid_reason() const {
  if (max_tasks > held_karp_max_tasks)
    return fmt::format("max_tasks {} exceeds {}, the largest subset table the DP builds", max_tasks, held_karp_max_tasks);
  return {};
}

SolveResult solve_exact_dp(const Instance& instance, const TravelMatrices& travel, const ExactDpOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("exact DP: " + why);
  const std::size_t n = instance.num_tasks();
  if (n > options.max_tasks)
    throw std::invalid_argument(fmt::format(
        "exact DP: {} tasks exceed the limit of {} (ExactDpOptions::max_tasks, at most {}; time grows as 3^n)", n,
        options.max_tasks, held_karp_max_tasks));
  const auto start = std::chrono::steady_clock::now();
  SolveResult result;
  set_method(result.method, "allocation", std::string("exact-dp"));
  set_method(result.method, "objective", std::string(to_string(options.objective)));
  set_method(result.method, "max_tasks", static_cast<std::int64_t>(options.max_tasks));
  result.assignment.routes.assign(instance.vehicles().size(), {});
  const auto finish = [&](PlanStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    result.cost = assignment_cost(instance, travel, result.assignment);
    if (status == PlanStatus::infeasible) {
      result.cost.feasible = false;
      result.cost.reason = result.reason;
    }
    result.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };

  if (instance.has_mission_timing() || options.objective == Objective::latency) {
    PlanStatus status;
    std::string reason;
    solve_mission(instance, travel, options.objective, result, status, reason);
    result = finish(status, std::move(reason));
    if (status == PlanStatus::optimal && !result.cost.feasible)
      throw std::logic_error("exact DP: built an infeasible assignment: " + result.cost.reason);
    return result;
  }

  const RouteTable table(instance, travel);
  if (table.servable() != table.all_tasks()) return finish(PlanStatus::infeasible, infeasibility_reason(instance, table));

  double limit = inf;
  if (options.objective == Objective::makespan && n > 0) {
    // The optimal makespan is the duration of some feasible route: bisect over the distinct values.
    std::vector<double> candidates;
    for (const TypeRoutes& type : table.types())
      for (std::size_t s = 1; s < type.duration_s.size(); ++s)
        if (type.duration_s[s] < inf) candidates.push_back(type.duration_s[s]);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    if (!coverable(table.types(), n, candidates.back())) return finish(PlanStatus::infeasible, infeasibility_reason(instance, table));
    std::size_t lo = 0, hi = candidates.size() - 1;  // invariant: coverable at candidates[hi]
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (coverable(table.types(), n, candidates[mid]))
        hi = mid;
      else
        lo = mid + 1;
    }
    limit = candidates[hi];
  }
  const Partition best = best_partition(table.types(), n, limit);
  if (best.key.distance == inf) return finish(PlanStatus::infeasible, infeasibility_reason(instance, table));

  for (std::size_t slot = 0; slot < table.types().size(); ++slot) {
    std::size_t next = 0;
    for (TaskMask r : best.routes[slot]) {
      while (instance.vehicles()[next].type != table.types()[slot].type) ++next;
      result.assignment.routes[next++] = table.order(slot, r);
    }
  }
  result = finish(PlanStatus::optimal, {});
  if (!result.cost.feasible) throw std::logic_error("exact DP: built an infeasible assignment: " + result.cost.reason);
  return result;
}

}  // namespace rescueplan::exact
