#include "heuristics/memetic/mission_route.h"

#include <algorithm>
#include <vector>

#include "formulation/sortie_schedule.h"
#include "formulation/tolerance.h"
#include "heuristics/route_score.h"

namespace rescueplan::heuristics::memetic {

MissionRouteScore score_mission_route(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                                      std::span<const std::size_t> nodes, Objective objective, double sortie_excess_m) {
  std::vector<std::size_t> tasks(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) tasks[k] = nodes[k] - 1;
  MissionRouteScore out;
  auto take = [&](const SortieSchedule& s) {
    out.duration_s = s.duration_s;
    out.distance_m = s.distance_m;
    out.weighted_latency_s = s.weighted_latency_s;
  };
  if (tasks.empty()) return out;
  if (auto cut = best_sortie_cut(instance, type, m, tasks, objective)) {
    take(*cut);
    return out;
  }
  out.feasible = false;
  const std::vector<std::size_t> sizes =
      type.sorties == 1 ? std::vector<std::size_t>{tasks.size()} : greedy_sortie_sizes(instance, type, m, tasks);
  const SortieSchedule s = schedule_sorties(instance, type, m, tasks, sizes);
  take(s);
  const auto extra = static_cast<double>(std::max<std::ptrdiff_t>(0, std::ssize(sizes) - type.sorties));
  double excess_m = extra * sortie_excess_m;
  std::size_t next = 0;
  for (std::size_t size : sizes) {
    const SortieSchedule one = schedule_sorties(instance, type, m, std::span(tasks).subspan(next, size));
    next += size;
    if (!within_limit(one.max_sortie_load_kg, type.payload_kg)) out.load_excess_kg += one.max_sortie_load_kg - type.payload_kg;
    if (!within_limit(one.distance_m, type.range_m)) excess_m += one.distance_m - type.range_m;  // +inf: unreachable
  }
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Task& task = instance.tasks()[tasks[i]];
    if (task.has_deadline()) excess_m += std::max(0.0, s.arrivals_s[i] - task.deadline_s) * type.speed_mps;
  }
  // A break within the tolerances' reach still makes the route infeasible: price it as a metre.
  if (!(excess_m > 0.0) && !(out.load_excess_kg > 0.0)) excess_m = 1.0;
  out.time_excess_m = excess_m;
  return out;
}

MissionRouteScorer::MissionRouteScorer(const Instance& instance, std::vector<const DistanceMatrix*> matrices,
                                       Objective objective, double sortie_excess_m)
    : instance_(&instance), matrices_(std::move(matrices)), objective_(objective), sortie_excess_m_(sortie_excess_m),
      slots_(matrices_.size() * slots_per_type) {
  for (std::size_t k = 0; k < matrices_.size(); ++k)
    for (std::size_t q = 0; q < slots_per_type; ++q)
      slots_[k * slots_per_type + q].search.reset(instance, instance.vehicle_types()[k], *matrices_[k], objective);
}

MissionRouteScore MissionRouteScorer::score(std::size_t type_index, std::span<const std::size_t> nodes) {
  const VehicleType& type = instance_->vehicle_types()[type_index];
  const DistanceMatrix& m = *matrices_[type_index];
  tasks_.resize(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) tasks_[k] = nodes[k] - 1;
  MissionRouteScore out;
  if (tasks_.empty()) return out;
  auto take = [&](const SortieSchedule& s) {
    out.duration_s = s.duration_s;
    out.distance_m = s.distance_m;
    out.weighted_latency_s = s.weighted_latency_s;
  };

  // The slot sharing the longest prefix, the least recently used among equals.
  Slot* slot = nullptr;
  std::size_t shared = 0;
  for (std::size_t q = 0; q < slots_per_type; ++q) {
    Slot& candidate = slots_[type_index * slots_per_type + q];
    const auto have = candidate.search.tasks();
    const auto common = static_cast<std::size_t>(
        std::mismatch(have.begin(), have.end(), tasks_.begin(), tasks_.end()).first - have.begin());
    if (!slot || common > shared || (common == shared && candidate.used < slot->used)) {
      slot = &candidate;
      shared = common;
    }
  }
  slot->used = ++clock_;
  slot->search.assign(tasks_);
  if (slot->search.best(schedule_)) {
    take(schedule_);
    return out;
  }

  // As score_mission_route: the greedy cut and what it breaks.
  out.feasible = false;
  if (type.sorties == 1)
    sizes_.assign(1, tasks_.size());
  else
    greedy_sortie_sizes(*instance_, type, m, tasks_, sizes_);
  schedule_sorties(*instance_, type, m, tasks_, sizes_, schedule_);
  const SortieSchedule& s = schedule_;
  take(s);
  const auto extra = static_cast<double>(std::max<std::ptrdiff_t>(0, std::ssize(sizes_) - type.sorties));
  double excess_m = extra * sortie_excess_m_;
  std::size_t next = 0;
  for (std::size_t size : sizes_) {
    schedule_sorties(*instance_, type, m, std::span<const std::size_t>(tasks_).subspan(next, size), {}, sortie_);
    next += size;
    if (!within_limit(sortie_.max_sortie_load_kg, type.payload_kg)) out.load_excess_kg += sortie_.max_sortie_load_kg - type.payload_kg;
    if (!within_limit(sortie_.distance_m, type.range_m)) excess_m += sortie_.distance_m - type.range_m;
  }
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    const Task& task = instance_->tasks()[tasks_[i]];
    if (task.has_deadline()) excess_m += std::max(0.0, s.arrivals_s[i] - task.deadline_s) * type.speed_mps;
  }
  if (!(excess_m > 0.0) && !(out.load_excess_kg > 0.0)) excess_m = 1.0;
  out.time_excess_m = excess_m;
  return out;
}

}  // namespace rescueplan::heuristics::memetic
