#include "heuristics/route_score.h"

#include <algorithm>
#include <cmath>

#include "formulation/tolerance.h"

namespace rescueplan::heuristics {

bool needs_mission_timing(const Instance& instance, Objective objective) {
  return objective == Objective::latency || instance.has_mission_timing();
}

std::vector<std::size_t> greedy_sortie_sizes(const Instance& instance, const VehicleType& type,
                                             const DistanceMatrix& m, std::span<const std::size_t> route) {
  std::vector<std::size_t> sizes;
  greedy_sortie_sizes(instance, type, m, route, sizes);
  return sizes;
}

void greedy_sortie_sizes(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                         std::span<const std::size_t> route, std::vector<std::size_t>& sizes) {
  sizes.clear();
  double load = 0.0, open = 0.0;
  std::size_t at = 0;
  for (std::size_t t : route) {
    const double demand = instance.tasks()[t].demand_kg;
    const bool fits = !sizes.empty() && within_limit(load + demand, type.payload_kg) &&
                      within_limit(open + m(at, t + 1) + m(t + 1, 0), type.range_m);
    if (!fits) {
      sizes.push_back(0);
      load = open = 0.0;
      at = 0;
    }
    ++sizes.back();
    load += demand;
    open += m(at, t + 1);
    at = t + 1;
  }
}

RouteScore score_route(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                       std::span<const std::size_t> route, Objective objective, const Penalties& penalties) {
  RouteScore score;
  if (auto cut = best_sortie_cut(instance, type, m, route, objective)) {
    score.schedule = std::move(*cut);
    return score;
  }
  score.feasible = false;
  const std::vector<std::size_t> sizes =
      type.sorties == 1 ? std::vector<std::size_t>{route.size()} : greedy_sortie_sizes(instance, type, m, route);
  score.schedule = schedule_sorties(instance, type, m, route, sizes);
  const SortieSchedule& s = score.schedule;
  // One violation for each sortie too many, each late task, and an overloaded or overlong sortie; the amounts
  // in kilograms, metres, and seconds of lateness converted to metres at the vehicle's speed.
  double violations = static_cast<double>(s.late_tasks);
  violations += static_cast<double>(std::max<std::ptrdiff_t>(0, static_cast<std::ptrdiff_t>(sizes.size()) - type.sorties));
  double over_kg = 0.0, over_m = 0.0;
  std::size_t next = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const std::span<const std::size_t> sortie = route.subspan(next, sizes[k]);
    next += sizes[k];
    const SortieSchedule one = schedule_sorties(instance, type, m, sortie);
    if (!within_limit(one.max_sortie_load_kg, type.payload_kg)) {
      violations += 1.0;
      over_kg += one.max_sortie_load_kg - type.payload_kg;
    }
    if (!within_limit(one.distance_m, type.range_m)) {
      violations += 1.0;
      over_m += one.distance_m - type.range_m;  // +infinity when unreachable
    }
  }
  double late_s = 0.0;
  for (std::size_t i = 0; i < route.size(); ++i) {
    const Task& task = instance.tasks()[route[i]];
    if (task.has_deadline()) late_s += std::max(0.0, s.arrivals_s[i] - task.deadline_s);
  }
  score.penalty = penalties.per_violation * std::max(violations, 1.0) + penalties.per_kg * over_kg;
  if (penalties.per_m > 0.0) score.penalty += penalties.per_m * (over_m + late_s * type.speed_mps);
  return score;
}

}  // namespace rescueplan::heuristics
