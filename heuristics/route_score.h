#pragma once
// What the paper's heuristics (random, k-means, GA, EGA, CMA-ES) score a vehicle's ordered tasks by when the
// mission model is in play: sorties, deadlines, or the latency objective. The route is cut into sorties by
// best_sortie_cut (formulation/sortie_schedule.h), and when no cut keeps range, payload, the sortie count
// and every deadline, a greedy cut is scored with penalties, so that the search is led towards feasibility
// instead of seeing one flat wall.

#include <span>
#include <vector>

#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/sortie_schedule.h"
#include "heuristics/fitness.h"

namespace rescueplan::heuristics {

// Whether routes must be timed by the mission rule: the paper's model (one sortie, no deadline, makespan or
// distance) is scored by route length alone, exactly as before.
bool needs_mission_timing(const Instance& instance, Objective objective);

struct RouteScore {
  SortieSchedule schedule;  // the best feasible cut, or the greedy cut when none is feasible
  bool feasible = true;
  double penalty = 0.0;     // 0 when feasible
};

RouteScore score_route(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                       std::span<const std::size_t> route, Objective objective, const Penalties& penalties);

// Tasks per sortie, cutting greedily (next fit): a sortie ends where the next task would take it over the
// payload or its round trip over the range. At least one task per sortie; the count is not limited.
std::vector<std::size_t> greedy_sortie_sizes(const Instance& instance, const VehicleType& type,
                                             const DistanceMatrix& m, std::span<const std::size_t> route);
// The same into `sizes`, whose storage is reused.
void greedy_sortie_sizes(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                         std::span<const std::size_t> route, std::vector<std::size_t>& sizes);

}  // namespace rescueplan::heuristics
