#pragma once
// What the memetic search knows of one route under the mission model (sorties, deadlines, or the latency
// objective): the route timed by its best cut into sorties (formulation/sortie_schedule.h, exact per
// order), or, when no cut keeps range, payload, the sortie count and every deadline, by the greedy cut of
// heuristics/route_score.h with the amounts by which it breaks them. The amounts are kept apart from the
// penalty weights so that the solver's adaptive weights price them (cost_evaluator.h).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/sortie_cut_search.h"

namespace rescueplan::heuristics::memetic {

struct MissionRouteScore {
  bool feasible = true;
  double duration_s = 0.0;          // back at the base after the last sortie
  double distance_m = 0.0;
  double weighted_latency_s = 0.0;  // sum of priority x arrival
  double load_excess_kg = 0.0;      // over payload, summed over sorties
  // Metres over range summed over sorties, plus lateness in metres at the vehicle's speed, plus one round
  // trip to the farthest task (`sortie_excess_m`) per sortie beyond the type's count. Positive whenever the
  // route is infeasible and not overloaded, so that "no excess" means feasible. +infinity when unreachable.
  double time_excess_m = 0.0;
};

// `nodes`: the route's task nodes (matrix indices, task t is node t + 1), in order, without the base.
MissionRouteScore score_mission_route(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                                      std::span<const std::size_t> nodes, Objective objective, double sortie_excess_m);

// score_mission_route, the same numbers bit for bit, for a search that scores many routes: no allocation
// once warm, and per vehicle type a few best-cut searches (SortieCutSearch) that keep the labels of the
// last route searched on them; a route goes to the one sharing the most first tasks with it, so that a
// move's route, which mostly keeps the first tasks of the route it changes, and split's segments, which grow
// by one task, are searched only past what they share. Not thread-safe: one per search.
class MissionRouteScorer {
 public:
  // matrices[k]: the matrix of vehicle type k. The references are kept.
  MissionRouteScorer(const Instance& instance, std::vector<const DistanceMatrix*> matrices, Objective objective,
                     double sortie_excess_m);
  MissionRouteScore score(std::size_t type, std::span<const std::size_t> nodes);

 private:
  struct Slot {
    SortieCutSearch search;
    std::uint64_t used = 0;  // the clock of its last use
  };
  static constexpr std::size_t slots_per_type = 4;
  const Instance* instance_;
  std::vector<const DistanceMatrix*> matrices_;
  Objective objective_;
  double sortie_excess_m_;
  std::vector<Slot> slots_;  // type k's at k * slots_per_type
  std::uint64_t clock_ = 0;
  std::vector<std::size_t> tasks_, sizes_;
  SortieSchedule schedule_, sortie_;
};

}  // namespace rescueplan::heuristics::memetic
