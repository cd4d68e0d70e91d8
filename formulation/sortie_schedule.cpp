#include "formulation/sortie_schedule.h"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <numeric>

#include "formulation/tolerance.h"

namespace rescueplan {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// One way to have served a prefix of the route: when the vehicle is back at the base, what it has cost in
// the secondary quantity (distance, or weighted latency), and how it got there.
struct Label {
  double finish_s = 0.0;
  double secondary = 0.0;
  double distance_m = 0.0;
  std::size_t served = 0;  // tasks served so far
  std::size_t parent = 0;  // index into the label store; the root is its own parent
};

bool dominates(const Label& a, const Label& b) { return a.finish_s <= b.finish_s && a.secondary <= b.secondary; }

// Inserts `candidate` into a Pareto front of label indices, dropping those it dominates.
void insert_pareto(std::vector<std::size_t>& front, std::vector<Label>& store, const Label& candidate) {
  for (std::size_t i : front)
    if (dominates(store[i], candidate)) return;
  std::erase_if(front, [&](std::size_t i) { return dominates(candidate, store[i]); });
  store.push_back(candidate);
  front.push_back(store.size() - 1);
}

// The key each objective ranks whole routes by, lexicographically.
std::pair<double, double> route_key(const SortieSchedule& s, Objective objective) {
  switch (objective) {
    case Objective::makespan: return {s.duration_s, s.distance_m};
    case Objective::distance: return {s.distance_m, s.duration_s};
    case Objective::latency: return {s.weighted_latency_s, s.duration_s};
  }
  return {s.duration_s, s.distance_m};
}

}  // namespace

SortieSchedule schedule_sorties(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                                std::span<const std::size_t> tasks, std::span<const std::size_t> sortie_sizes) {
  SortieSchedule s;
  if (tasks.empty()) return s;
  if (sortie_sizes.empty())
    s.sortie_sizes = {tasks.size()};
  else
    s.sortie_sizes.assign(sortie_sizes.begin(), sortie_sizes.end());
  double clock = type.ready_s;
  std::size_t next = 0;
  for (std::size_t k = 0; k < s.sortie_sizes.size(); ++k) {
    if (k > 0) clock += type.turnaround_s;
    double length = 0.0, load = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < s.sortie_sizes[k] && next < tasks.size(); ++i, ++next) {
      const Task& task = instance.tasks()[tasks[next]];
      const double leg = m(at, tasks[next] + 1);
      length += leg;
      clock += leg / type.speed_mps;
      s.arrivals_s.push_back(clock);
      s.weighted_latency_s += task.priority * clock;
      if (!within_limit(clock, task.deadline_s)) ++s.late_tasks;
      clock += task.service_time_s;
      load += task.demand_kg;
      at = tasks[next] + 1;
    }
    const double back = m(at, 0);
    length += back;
    clock += back / type.speed_mps;
    s.distance_m += length;
    s.max_sortie_distance_m = std::max(s.max_sortie_distance_m, length);
    s.max_sortie_load_kg = std::max(s.max_sortie_load_kg, load);
  }
  s.duration_s = clock;
  return s;
}

std::optional<std::string> schedule_violation(const Instance& instance, const VehicleType& type,
                                              const SortieSchedule& s) {
  (void)instance;
  if (s.sortie_sizes.size() > static_cast<std::size_t>(type.sorties))
    return fmt::format("{} sorties, more than the {} a {} vehicle may fly", s.sortie_sizes.size(), type.sorties, type.name);
  if (!within_limit(s.max_sortie_load_kg, type.payload_kg))
    return fmt::format("a sortie's load {:g} kg exceeds payload {:g} kg", s.max_sortie_load_kg, type.payload_kg);
  if (!within_limit(s.max_sortie_distance_m, type.range_m))
    return fmt::format("a sortie of {:.1f} m exceeds range {:g} m", s.max_sortie_distance_m, type.range_m);
  if (s.late_tasks > 0) return fmt::format("{} task(s) reached after their deadline", s.late_tasks);
  return std::nullopt;
}

double route_objective(const SortieSchedule& s, Objective objective) { return route_key(s, objective).first; }

std::optional<SortieSchedule> best_sortie_cut(const Instance& instance, const VehicleType& type,
                                              const DistanceMatrix& m, std::span<const std::size_t> tasks,
                                              Objective objective) {
  const std::size_t n = tasks.size();
  if (type.sorties == 1 || n == 0) {
    SortieSchedule s = schedule_sorties(instance, type, m, tasks);
    if (schedule_violation(instance, type, s)) return std::nullopt;
    return s;
  }
  const std::size_t max_sorties = std::min<std::size_t>(static_cast<std::size_t>(type.sorties), n);
  const bool latency = objective == Objective::latency;

  // fronts[k][j]: labels with j tasks served in k sorties.
  std::vector<std::vector<std::vector<std::size_t>>> fronts(max_sorties + 1, std::vector<std::vector<std::size_t>>(n + 1));
  std::vector<Label> store{Label{}};
  fronts[0][0] = {0};
  for (std::size_t k = 0; k < max_sorties; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      if (fronts[k][i].empty()) continue;
      // Extend one sortie over tasks[i..j) for every j; its cost relative to its start time.
      double open_length = 0.0, travel_s = 0.0, load = 0.0, weight = 0.0, relative_latency = 0.0;
      double latest_start = infinity;
      std::size_t at = 0;
      for (std::size_t j = i; j < n; ++j) {
        const Task& task = instance.tasks()[tasks[j]];
        const double leg = m(at, tasks[j] + 1);
        open_length += leg;
        travel_s += leg / type.speed_mps;
        load += task.demand_kg;
        // Beyond the payload, or already beyond the range before the way back: no longer sortie is possible.
        if (!within_limit(load, type.payload_kg) || !within_limit(open_length, type.range_m)) break;
        const double offset = travel_s;  // arrival after the sortie's start
        weight += task.priority;
        relative_latency += task.priority * offset;
        if (task.has_deadline()) latest_start = std::min(latest_start, task.deadline_s - offset);
        travel_s += task.service_time_s;
        at = tasks[j] + 1;
        const double back = m(at, 0);
        const double length = open_length + back;
        if (!within_limit(length, type.range_m)) continue;
        const double duration = travel_s + back / type.speed_mps;
        // fronts[k][i] is not the front being extended (k + 1), so it may be read in place; the parent label
        // is copied because insert_pareto may grow the store and move it.
        for (std::size_t li : fronts[k][i]) {
          const Label parent = store[li];
          const double start = k == 0 ? type.ready_s : parent.finish_s + type.turnaround_s;
          // The same comparison schedule_sorties makes, task by task, decides lateness: recheck exactly
          // when the slack test is close.
          if (start > latest_start + 1e-9 * std::max(1.0, std::abs(latest_start))) continue;
          Label next;
          next.finish_s = start + duration;
          next.distance_m = parent.distance_m + length;
          next.secondary = latency ? parent.secondary + weight * start + relative_latency : next.distance_m;
          next.served = j + 1;
          next.parent = li;
          insert_pareto(fronts[k + 1][j + 1], store, next);
        }
      }
    }

  std::optional<SortieSchedule> best;
  for (std::size_t k = 1; k <= max_sorties; ++k)
    for (std::size_t li : fronts[k][n]) {
      std::vector<std::size_t> sizes;
      for (std::size_t at = li; at != 0; at = store[at].parent)
        sizes.push_back(store[at].served - store[store[at].parent].served);
      std::reverse(sizes.begin(), sizes.end());
      SortieSchedule s = schedule_sorties(instance, type, m, tasks, sizes);
      // The labels' slack test and the schedule's per-task test agree but for rounding; the schedule decides.
      if (schedule_violation(instance, type, s)) continue;
      if (!best || route_key(s, objective) < route_key(*best, objective)) best = std::move(s);
    }
  return best;
}

}  // namespace rescueplan
