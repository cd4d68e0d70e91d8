#include "formulation/sortie_schedule.h"

#include <algorithm>
#include <fmt/format.h>

#include "formulation/sortie_cut_search.h"
#include "formulation/tolerance.h"

namespace rescueplan {

SortieSchedule schedule_sorties(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                                std::span<const std::size_t> tasks, std::span<const std::size_t> sortie_sizes) {
  SortieSchedule s;
  schedule_sorties(instance, type, m, tasks, sortie_sizes, s);
  return s;
}

void schedule_sorties(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                      std::span<const std::size_t> tasks, std::span<const std::size_t> sortie_sizes, SortieSchedule& s) {
  s.sortie_sizes.clear();
  s.arrivals_s.clear();
  s.distance_m = s.duration_s = s.weighted_latency_s = s.max_sortie_distance_m = s.max_sortie_load_kg = 0.0;
  s.late_tasks = 0;
  if (tasks.empty()) return;
  if (sortie_sizes.empty())
    s.sortie_sizes.push_back(tasks.size());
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
      clock = std::max(clock, task.release_s);  // early: it waits there (0 changes nothing)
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

bool keeps_limits(const VehicleType& type, const SortieSchedule& s) {
  return s.sortie_sizes.size() <= static_cast<std::size_t>(type.sorties) && within_limit(s.max_sortie_load_kg, type.payload_kg) &&
         within_limit(s.max_sortie_distance_m, type.range_m) && s.late_tasks == 0;
}

std::pair<double, double> route_rank(const SortieSchedule& s, Objective objective) {
  switch (objective) {
    case Objective::makespan: return {s.duration_s, s.distance_m};
    case Objective::distance: return {s.distance_m, s.duration_s};
    case Objective::latency: return {s.weighted_latency_s, s.duration_s};
  }
  return {s.duration_s, s.distance_m};
}

double route_objective(const SortieSchedule& s, Objective objective) { return route_rank(s, objective).first; }

std::optional<SortieSchedule> best_sortie_cut(const Instance& instance, const VehicleType& type,
                                              const DistanceMatrix& m, std::span<const std::size_t> tasks,
                                              Objective objective) {
  SortieCutSearch search;
  search.reset(instance, type, m, objective);
  search.assign(tasks);
  SortieSchedule s;
  if (!search.best(s)) return std::nullopt;
  return s;
}

}  // namespace rescueplan
