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

// Inserts `candidate` into a Pareto front of indices into `store`, dropping those it dominates.
template <class Label>
void insert_pareto(std::vector<std::uint32_t>& front, std::vector<Label>& store, const Label& candidate) {
  for (std::uint32_t i : front)
    if (dominates(store[i], candidate)) return;
  std::erase_if(front, [&](std::uint32_t i) { return dominates(candidate, store[i]); });
  store.push_back(candidate);
  front.push_back(static_cast<std::uint32_t>(store.size() - 1));
}

void insert_option(std::vector<SortieOption>& options, const SortieOption& candidate) {
  for (const SortieOption& o : options)
    if (dominates(o, candidate)) return;
  std::erase_if(options, [&](const SortieOption& o) { return dominates(candidate, o); });
  options.push_back(candidate);
}

// The latest arrival a deadline admits in the DP: half the evaluator's tolerance above it (within_limit),
// so that a plan the DP keeps is never late by the evaluator's per-task sums, which round differently.
double latest_arrival(const Task& task) {
  return task.has_deadline() ? task.deadline_s + 0.5 * kLimitRelativeTolerance * std::abs(task.deadline_s) : inf;
}

// Level 1: every sortie option of every task subset for one type (docs/exact.md).
void build_sorties(const Instance& instance, const VehicleType& type, const DistanceMatrix& m, bool latency,
                   VehiclePlans::Store& store) {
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
  auto& labels = store.sortie_labels;
  store.options.assign(full, {});
  const auto arrive = [&](SortieLabel& l, std::size_t task, double leg) {
    l.length_m += leg;
    l.time_s += leg / type.speed_mps;
    l.slack_s = std::min(l.slack_s, latest_arrival(tasks[task]) - l.time_s);
    if (latency) l.latency_s += tasks[task].priority * l.time_s;
    l.time_s += tasks[task].service_time_s;
    l.last = static_cast<std::uint8_t>(task);
  };
  for (std::size_t j = 0; j < n; ++j) {
    const double leg = m(0, j + 1);
    if (!(load[std::size_t{1} << j] <= type.payload_kg) || !std::isfinite(leg) || !(leg <= type.range_m)) continue;
    SortieLabel l{0.0, 0.0, 0.0, inf, VehiclePlans::root, 0};
    arrive(l, j, leg);
    if (l.slack_s >= 0.0) insert_pareto(fronts[(std::size_t{1} << j) * n + j], labels, l);
  }
  for (std::size_t s = 1; s < full; ++s)
    for (std::size_t j = 0; j < n; ++j) {
      if (!(s >> j & 1)) continue;
      const std::vector<std::uint32_t> front = fronts[s * n + j];  // a copy: the store grows below
      for (std::uint32_t li : front) {
        const SortieLabel from = labels[li];
        const double back = m(j + 1, 0);
        if (std::isfinite(back) && from.length_m + back <= type.range_m)
          insert_option(store.options[s], {from.length_m + back, from.time_s + back / type.speed_mps, from.latency_s,
                                           from.slack_s, weight[s], li});
        for (std::size_t k = 0; k < n; ++k) {
          if (s >> k & 1) continue;
          const std::size_t next = s | std::size_t{1} << k;
          const double leg = m(j + 1, k + 1);
          // Legs are never negative, so a partial sortie beyond the range stays beyond it.
          if (!(load[next] <= type.payload_kg) || !std::isfinite(leg) || !(from.length_m + leg <= type.range_m)) continue;
          SortieLabel l = from;
          l.parent = li;
          arrive(l, k, leg);
          if (l.slack_s >= 0.0) insert_pareto(fronts[next * n + k], labels, l);
        }
      }
    }
}

// Level 2: every plan of one vehicle of the type, over (tasks served, sorties flown).
void build_plans(std::size_t n, const VehicleType& type, Objective objective,
                 VehiclePlans::Store& store, TypePlans& out) {
  const std::size_t full = std::size_t{1} << n;
  const std::size_t all = full - 1;
  const std::size_t max_sorties = std::min<std::size_t>(static_cast<std::size_t>(type.sorties), n);
  const bool latency = objective == Objective::latency;
  auto& labels = store.plan_labels;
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
            l.finish_s = start + o.duration_s;
            l.distance_m = from.distance_m + o.length_m;
            l.cost = latency ? from.cost + o.weight * start + o.latency_s : l.distance_m;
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
    } else {
      out.plans[s] = {*std::min_element(plans.begin(), plans.end(), [](const VehiclePlan& a, const VehiclePlan& b) {
        return a.cost < b.cost || (a.cost == b.cost && a.duration_s < b.duration_s);
      })};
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
    build_sorties(instance, type, travel.of(type.kind), latency, store);
    TypePlans plans;
    plans.type = ti;
    plans.max_vehicles = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(type.count), n_));
    build_plans(n_, type, objective, store, plans);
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
