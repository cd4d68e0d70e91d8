#include "formulation/exact/vehicle_plans.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "formulation/tolerance.h"

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

using SortieLabel = VehiclePlans::SortieLabel;
using SortieOption = VehiclePlans::SortieOption;
using PlanLabel = VehiclePlans::PlanLabel;

bool dominates(const SortieLabel& a, const SortieLabel& b) {
  return a.length_m <= b.length_m && a.time_s <= b.time_s && a.latency_s <= b.latency_s && a.slack_s >= b.slack_s;
}
bool dominates(const SortieOption& a, const SortieOption& b) {
  return a.length_m <= b.length_m && a.duration_s <= b.duration_s && a.latency_s <= b.latency_s && a.slack_s >= b.slack_s;
}
bool dominates(const PlanLabel& a, const PlanLabel& b) { return a.finish_s <= b.finish_s && a.cost <= b.cost; }

// With release times (docs/exact.md, "Release times"), a sortie's times are no longer its start plus an
// offset: from a start t >= t0 (the type's ready time, the earliest any sortie leaves), a time of the sortie
// is max(t + offset, early), where `early` is that time for the start t0 (the releases it has waited for
// push it beyond t0 + offset), and its weighted latency sum_i p_i max(t + c_i, E_i), convex with slope at
// most the priority sum W. The base fields keep their meaning (offsets, slack); these add the early times.
struct TimedSortieLabel : SortieLabel {
  double early_s;          // the time leaving the last task (its service done) for the start t0
  double early_latency_s;  // the weighted latency for the start t0
};
struct TimedSortieOption : SortieOption {
  double early_s;  // back at the base, for the start t0
  double early_latency_s;
};

// Every start t >= t0 (up to b's slack) times a no later than b and at no greater latency: offsets and early
// times no greater (each time of a completion is then no later), and lat_a(t) <= lat_a(t0) + W (t - t0)
// <= W t + C_b <= lat_b(t), where C_b = sum p_i c_i is b's latency offset (its asymptote's intercept).
// Sufficient, not necessary: a front may keep more than it needs, never lose what it needs.
// `a` must be feasible for every start from t0 to its slack: labels late for every start are never stored.
bool dominates(const TimedSortieLabel& a, const TimedSortieLabel& b, double weight, double t0, bool latency) {
  return a.length_m <= b.length_m && a.time_s <= b.time_s && a.early_s <= b.early_s && a.slack_s >= b.slack_s &&
         (!latency || a.early_latency_s - weight * t0 <= b.latency_s);
}
bool dominates(const TimedSortieOption& a, const TimedSortieOption& b, double t0, bool latency) {
  return a.length_m <= b.length_m && a.duration_s <= b.duration_s && a.early_s <= b.early_s &&
         a.slack_s >= b.slack_s && (!latency || a.early_latency_s - a.weight * t0 <= b.latency_s);
}

// Inserts `candidate` into a Pareto front of indices into `store`, dropping those it dominates by `dom`.
template <class Label, class Dominates>
void insert_pareto(std::vector<std::uint32_t>& front, std::vector<Label>& store, const Label& candidate,
                   const Dominates& dom) {
  for (std::uint32_t i : front)
    if (dom(store[i], candidate)) return;
  std::erase_if(front, [&](std::uint32_t i) { return dom(candidate, store[i]); });
  store.push_back(candidate);
  front.push_back(static_cast<std::uint32_t>(store.size() - 1));
}
template <class Label>
void insert_pareto(std::vector<std::uint32_t>& front, std::vector<Label>& store, const Label& candidate) {
  insert_pareto(front, store, candidate, [](const Label& a, const Label& b) { return dominates(a, b); });
}

template <class Option, class Dominates>
void insert_option(std::vector<Option>& options, const Option& candidate, const Dominates& dom) {
  for (const Option& o : options)
    if (dom(o, candidate)) return;
  std::erase_if(options, [&](const Option& o) { return dom(candidate, o); });
  options.push_back(candidate);
}

// The latest arrival a deadline admits in the DP: half the evaluator's tolerance above it (within_limit),
// so that a plan the DP keeps is never late by the evaluator's per-task sums, which round differently.
double latest_arrival(const Task& task) {
  return task.has_deadline() ? task.deadline_s + 0.5 * kLimitRelativeTolerance * std::abs(task.deadline_s) : inf;
}

// What both level-1 policies read: the tasks, the vehicle type, and whether latency is summed.
struct SortieContext {
  const std::vector<Task>& tasks;
  const VehicleType& type;
  bool latency;
};

// What level 1 keeps and compares without release times: a sortie's times are its start plus its offsets.
struct PlainSorties : SortieContext {
  using Label = SortieLabel;
  using Option = SortieOption;

  Label start() const { return {0.0, 0.0, 0.0, inf, VehiclePlans::root, 0}; }
  // Returns false when the task is late for every start.
  bool arrive(Label& l, std::size_t task, double leg) const {
    l.length_m += leg;
    l.time_s += leg / type.speed_mps;
    l.slack_s = std::min(l.slack_s, latest_arrival(tasks[task]) - l.time_s);
    if (latency) l.latency_s += tasks[task].priority * l.time_s;
    l.time_s += tasks[task].service_time_s;
    l.last = static_cast<std::uint8_t>(task);
    return l.slack_s >= 0.0;
  }
  // Offsets alone decide: the mask's priority sum does not enter.
  bool label_dominates(const Label& a, const Label& b, double /*weight*/) const { return dominates(a, b); }
  bool option_dominates(const Option& a, const Option& b) const { return dominates(a, b); }
  // `from` (label `li` of a mask of priority sum `weight`) flown back to the base over `back`.
  Option close(const Label& from, std::uint32_t li, double back, double weight) const {
    return {from.length_m + back, from.time_s + back / type.speed_mps, from.latency_s, from.slack_s, weight, li};
  }
};

// What level 1 keeps and compares with release times: each label also carries its early times
// (TimedSortieLabel), and dominance holds for every start from the type's ready time t0.
struct TimedSorties : SortieContext {
  using Label = TimedSortieLabel;
  using Option = TimedSortieOption;

  Label start() const { return {{0.0, 0.0, 0.0, inf, VehiclePlans::root, 0}, type.ready_s, 0.0}; }
  // Returns false when the task is late for every start. A label whose task is reached after its deadline
  // even from the start t0 (a release past what the deadline allows, with the waits before it) is dropped,
  // as one whose slack is negative is; kept, it could dominate a label that is feasible
  // (tests/exact/release_times_test.cpp, ExactDpDeadSortieDominatesNothing).
  bool arrive(Label& l, std::size_t task, double leg) const {
    const Task& t = tasks[task];
    l.length_m += leg;
    l.time_s += leg / type.speed_mps;
    l.early_s = std::max(l.early_s + leg / type.speed_mps, t.release_s);
    l.slack_s = std::min(l.slack_s, latest_arrival(t) - l.time_s);
    if (latency) {
      l.latency_s += t.priority * l.time_s;
      l.early_latency_s += t.priority * l.early_s;
    }
    l.time_s += t.service_time_s;
    const bool in_time = l.early_s <= latest_arrival(t);
    l.early_s += t.service_time_s;
    l.last = static_cast<std::uint8_t>(task);
    return in_time && l.slack_s >= 0.0;
  }
  bool label_dominates(const Label& a, const Label& b, double weight) const {
    return dominates(a, b, weight, type.ready_s, latency);
  }
  bool option_dominates(const Option& a, const Option& b) const { return dominates(a, b, type.ready_s, latency); }
  Option close(const Label& from, std::uint32_t li, double back, double weight) const {
    return {{from.length_m + back, from.time_s + back / type.speed_mps, from.latency_s, from.slack_s, weight, li},
            from.early_s + back / type.speed_mps,
            from.early_latency_s};
  }
};

// Level 1: every sortie option of every task subset for one type (docs/exact.md), with or without release
// times by `policy` (PlainSorties, TimedSorties): what a label carries, how a task is reached, what
// dominates. A template, as build_plans is, so that without releases the loops are what they were, as fast.
// Appends the labels to `labels`; options[s] gets the options of mask s.
template <class Policy>
void build_sorties(const Instance& instance, const VehicleType& type, const DistanceMatrix& m, const Policy& policy,
                   std::vector<typename Policy::Label>& labels,
                   std::vector<std::vector<typename Policy::Option>>& options) {
  using Label = typename Policy::Label;
  using Option = typename Policy::Option;
  const std::size_t n = instance.num_tasks();
  const std::size_t full = std::size_t{1} << n;
  const auto& tasks = instance.tasks();
  std::vector<double> load(full, 0.0), weight(full, 0.0);
  for (std::size_t s = 1; s < full; ++s) {
    const std::size_t t = static_cast<std::size_t>(std::countr_zero(s));
    load[s] = load[s & (s - 1)] + tasks[t].demand_kg;
    weight[s] = weight[s & (s - 1)] + tasks[t].priority;
  }
  std::vector<std::vector<std::uint32_t>> fronts(full * n);
  options.assign(full, {});
  // A label is compared only with those of its own front, whose mask s gives the priority sum.
  const auto insert_label = [&](std::size_t s, std::size_t last, const Label& l) {
    insert_pareto(fronts[s * n + last], labels, l,
                  [&](const Label& a, const Label& b) { return policy.label_dominates(a, b, weight[s]); });
  };
  const auto option_dominates = [&](const Option& a, const Option& b) { return policy.option_dominates(a, b); };
  for (std::size_t j = 0; j < n; ++j) {
    const double leg = m(0, j + 1);
    if (!(load[std::size_t{1} << j] <= type.payload_kg) || !std::isfinite(leg) || !(leg <= type.range_m)) continue;
    Label l = policy.start();
    if (policy.arrive(l, j, leg)) insert_label(std::size_t{1} << j, j, l);
  }
  for (std::size_t s = 1; s < full; ++s)
    for (std::size_t j = 0; j < n; ++j) {
      if (!(s >> j & 1)) continue;
      const std::vector<std::uint32_t> front = fronts[s * n + j];  // a copy: the store grows below
      for (std::uint32_t li : front) {
        const Label from = labels[li];
        const double back = m(j + 1, 0);
        if (std::isfinite(back) && from.length_m + back <= type.range_m)
          insert_option(options[s], policy.close(from, li, back, weight[s]), option_dominates);
        for (std::size_t k = 0; k < n; ++k) {
          if (s >> k & 1) continue;
          const std::size_t next = s | std::size_t{1} << k;
          const double leg = m(j + 1, k + 1);
          // Legs are never negative, so a partial sortie beyond the range stays beyond it.
          if (!(load[next] <= type.payload_kg) || !std::isfinite(leg) || !(from.length_m + leg <= type.range_m)) continue;
          Label l = from;
          l.parent = li;
          if (policy.arrive(l, k, leg)) insert_label(next, k, l);
        }
      }
    }
}

// Level 1 with release times. Level 2 times each option by walking its tasks from the actual start; only
// the base fields are kept.
void build_timed_sorties(const Instance& instance, const VehicleType& type, const DistanceMatrix& m, bool latency,
                         VehiclePlans::Store& store) {
  std::vector<TimedSortieLabel> labels;
  std::vector<std::vector<TimedSortieOption>> options;
  build_sorties(instance, type, m, TimedSorties{{instance.tasks(), type, latency}}, labels, options);
  store.sortie_labels.assign(labels.begin(), labels.end());
  store.options.assign(options.size(), {});
  for (std::size_t s = 1; s < options.size(); ++s) store.options[s].assign(options[s].begin(), options[s].end());
}

// The tasks of every option of every subset in visiting order, each option's at [begin, begin + |R|) of
// `tasks` (level 2 with release times walks them).
struct OptionOrders {
  std::vector<std::vector<std::uint32_t>> begin;  // by mask, by option
  std::vector<std::uint8_t> tasks;
};
OptionOrders option_orders(const VehiclePlans::Store& store) {
  OptionOrders out;
  out.begin.resize(store.options.size());
  std::vector<std::uint8_t> reversed;
  for (std::size_t s = 0; s < store.options.size(); ++s)
    for (const SortieOption& o : store.options[s]) {
      out.begin[s].push_back(static_cast<std::uint32_t>(out.tasks.size()));
      reversed.clear();
      for (std::uint32_t si = o.label; si != VehiclePlans::root; si = store.sortie_labels[si].parent)
        reversed.push_back(store.sortie_labels[si].last);
      out.tasks.insert(out.tasks.end(), reversed.rbegin(), reversed.rend());
    }
  return out;
}

// One sortie of `count` tasks leaving the base at `start`, timed as schedule_sorties times it (the same
// additions in the same order): false when a task is reached after latest_arrival.
bool walk_sortie(const Instance& instance, const VehicleType& type, const DistanceMatrix& m, const std::uint8_t* order,
                 std::size_t count, double start, double& finish, double& latency) {
  double clock = start;
  latency = 0.0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Task& task = instance.tasks()[order[i]];
    clock += m(at, order[i] + 1u) / type.speed_mps;
    clock = std::max(clock, task.release_s);
    if (clock > latest_arrival(task)) return false;
    latency += task.priority * clock;
    clock += task.service_time_s;
    at = order[i] + 1u;
  }
  finish = clock + m(at, 0) / type.speed_mps;
  return true;
}

// Level 2: every plan of one vehicle of the type, over (tasks served, sorties flown).
// Timed: release times, each (label, option) pair timed by walking the option's tasks from its start (a
// sortie is then not its start plus offsets) on `instance` and `m`; the (finish, cost) dominance holds as it
// is, every time being a non-decreasing function of the start. A template parameter, so that without
// releases the inner loop is what it was, as fast.
template <bool Timed>
void build_plans(std::size_t n, const VehicleType& type, Objective objective, VehiclePlans::Store& store,
                 TypePlans& out, const Instance* instance = nullptr, const DistanceMatrix* m = nullptr) {
  const std::size_t full = std::size_t{1} << n;
  const std::size_t all = full - 1;
  const std::size_t max_sorties = std::min<std::size_t>(static_cast<std::size_t>(type.sorties), n);
  const bool latency = objective == Objective::latency;
  auto& labels = store.plan_labels;
  const OptionOrders orders = Timed ? option_orders(store) : OptionOrders{};
  std::vector<std::vector<std::uint32_t>> fronts(full * (max_sorties + 1));
  labels.push_back({0.0, 0.0, 0.0, VehiclePlans::root, 0, 0});
  fronts[0] = {0};
  for (std::size_t s = 0; s < full; ++s)
    for (std::size_t k = 0; k < max_sorties; ++k) {
      const std::vector<std::uint32_t> front = fronts[s * (max_sorties + 1) + k];
      if (front.empty()) continue;
      const std::size_t rest = all & ~s;
      if (rest == 0) continue;
      // Every next sortie r, in every order: deadlines and latency depend on it. (Taking sorties by their
      // lowest task, as the partition DP does, would need that task in the state: plans of every subset
      // are built here, not one set's partitions.)
      for (std::size_t sub = rest;; sub = (sub - 1) & rest) {
        const std::size_t r = sub;
        const std::vector<SortieOption>& options = store.options[r];
        for (std::uint32_t li : front) {
          if (r == 0 || options.empty()) break;
          const PlanLabel from = labels[li];
          const double start = k == 0 ? type.ready_s : from.finish_s + type.turnaround_s;
          for (std::size_t oi = 0; oi < options.size(); ++oi) {
            const SortieOption& o = options[oi];
            if (start > o.slack_s) continue;
            PlanLabel l;
            l.distance_m = from.distance_m + o.length_m;
            if constexpr (Timed) {
              double sortie_latency = 0.0;
              if (!walk_sortie(*instance, type, *m, &orders.tasks[orders.begin[r][oi]],
                               static_cast<std::size_t>(std::popcount(r)), start, l.finish_s, sortie_latency))
                continue;
              l.cost = latency ? from.cost + sortie_latency : l.distance_m;
            } else {
              l.finish_s = start + o.duration_s;
              l.cost = latency ? from.cost + o.weight * start + o.latency_s : l.distance_m;
            }
            l.parent = li;
            l.sortie = static_cast<TaskMask>(r);
            l.option = static_cast<std::uint32_t>(oi);
            insert_pareto(fronts[(s | r) * (max_sorties + 1) + k + 1], labels, l);
          }
        }
        if (sub == 0) break;
      }
    }
  out.plans.assign(full, {});
  out.plans[0] = {VehiclePlan{0.0, 0.0, 0}};
  for (std::size_t s = 1; s < full; ++s) {
    std::vector<VehiclePlan> plans;
    for (std::size_t k = 1; k <= max_sorties; ++k)
      for (std::uint32_t li : fronts[s * (max_sorties + 1) + k]) plans.push_back({labels[li].cost, labels[li].finish_s, li});
    if (plans.empty()) continue;
    if (objective == Objective::makespan) {
      // Pareto in (duration, distance), by increasing duration and so decreasing distance.
      std::sort(plans.begin(), plans.end(), [](const VehiclePlan& a, const VehiclePlan& b) {
        return a.duration_s < b.duration_s || (a.duration_s == b.duration_s && a.cost < b.cost);
      });
      for (const VehiclePlan& p : plans)
        if (out.plans[s].empty() || p.cost < out.plans[s].back().cost) out.plans[s].push_back(p);
    } else if constexpr (!Timed) {
      out.plans[s] = {*std::min_element(plans.begin(), plans.end(), [](const VehiclePlan& a, const VehiclePlan& b) {
        return a.cost < b.cost || (a.cost == b.cost && a.duration_s < b.duration_s);
      })};
    } else {
      // With releases, plans that differ in cost only by rounding are common (tasks served at their releases
      // in either order, a sortie and its reverse), and their durations differ: the least duration among
      // the plans within 1e-12 of the least cost, so that the tie-break does not fall to the rounding.
      double least = inf;
      for (const VehiclePlan& p : plans) least = std::min(least, p.cost);
      const double tied = least + 1e-12 * std::max(1.0, std::abs(least));
      const VehiclePlan* pick = nullptr;
      for (const VehiclePlan& p : plans)
        if (p.cost <= tied && (pick == nullptr || p.duration_s < pick->duration_s ||
                               (p.duration_s == pick->duration_s && p.cost < pick->cost)))
          pick = &p;
      out.plans[s] = {*pick};
    }
  }
}

}  // namespace

VehiclePlans::VehiclePlans(const Instance& instance, const TravelMatrices& travel, Objective objective)
    : n_(instance.num_tasks()) {
  if (n_ > vehicle_plans_max_tasks)
    throw std::invalid_argument(fmt::format(
        "exact DP: {} tasks exceed the limit of {} of the mission model (sorties, deadlines or latency)", n_,
        vehicle_plans_max_tasks));
  const bool latency = objective == Objective::latency;
  for (std::size_t ti = 0; ti < instance.vehicle_types().size(); ++ti) {
    const VehicleType& type = instance.vehicle_types()[ti];
    if (type.count <= 0) continue;
    Store store;
    const DistanceMatrix& m = travel.of(type.kind);
    TypePlans plans;
    plans.type = ti;
    plans.max_vehicles = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(type.count), n_));
    if (instance.has_release_times()) {
      build_timed_sorties(instance, type, m, latency, store);
      build_plans<true>(n_, type, objective, store, plans, &instance, &m);
    } else {
      build_sorties(instance, type, m, PlainSorties{{instance.tasks(), type, latency}}, store.sortie_labels,
                    store.options);
      build_plans<false>(n_, type, objective, store, plans);
    }
    for (std::size_t s = 1; s < plans.plans.size(); ++s)
      if (!plans.plans[s].empty()) servable_ |= static_cast<TaskMask>(s);
    // The sortie labels' fronts are gone; the stores keep only what read_back follows.
    types_.push_back(std::move(plans));
    stores_.push_back(std::move(store));
  }
}

void VehiclePlans::read_back(std::size_t slot, const VehiclePlan& plan, std::vector<std::size_t>& route,
                             std::vector<std::size_t>& sortie_sizes) const {
  const Store& store = stores_[slot];
  route.clear();
  sortie_sizes.clear();
  std::vector<std::vector<std::size_t>> sorties;  // last sortie first
  for (std::uint32_t li = plan.label; li != root && store.plan_labels[li].parent != root;) {
    const PlanLabel& l = store.plan_labels[li];
    std::vector<std::size_t> tasks;
    for (std::uint32_t si = store.options[l.sortie][l.option].label; si != root; si = store.sortie_labels[si].parent)
      tasks.push_back(store.sortie_labels[si].last);
    std::reverse(tasks.begin(), tasks.end());
    sorties.push_back(std::move(tasks));
    li = l.parent;
  }
  for (auto it = sorties.rbegin(); it != sorties.rend(); ++it) {
    route.insert(route.end(), it->begin(), it->end());
    sortie_sizes.push_back(it->size());
  }
}

}  // namespace rescueplan::exact
