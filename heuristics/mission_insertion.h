#pragma once
// Greedy insertion under the mission model: the constructive allocation when routes are timed (deadlines,
// several sorties, releases, vehicles ready late, or the latency objective). Tasks with a deadline go first,
// earliest deadline first, then the rest by priority and weight; each is put where the run's objective
// grows least over the routes whose best cut into sorties (formulation/sortie_schedule.h) keeps every rule,
// deadlines included. A task no route can take that way goes where it adds the least length within payload
// and range, and the plan then reports what it breaks. Deterministic; one pass, no improvement.

#include <cstddef>
#include <vector>

#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::heuristics {

struct MissionInsertion {
  std::vector<std::vector<std::size_t>> routes;  // per vehicle (instance.vehicles()), task indices in order
  std::size_t forced = 0;  // tasks placed without a cut that keeps every rule
};

MissionInsertion mission_insertion(const Instance& instance, const TravelMatrices& travel, Objective objective);

}  // namespace rescueplan::heuristics
