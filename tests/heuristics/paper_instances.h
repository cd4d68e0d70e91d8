#pragma once
// The paper's setup (Section 5.1) without obstacles: 15 tasks within 7 km, 10 UAVs (16.667 m/s, 15 km, 5 kg)
// and 5 UGVs (8.333 m/s, 25 km, 50 kg), ~30 % of tasks heavier than 5 kg. Drawn by the scenario generator,
// which keeps only feasible draws; Euclidean distances.

#include <cstdint>

#include "formulation/scenario_generator.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::heuristics::testing {

inline Instance paper_instance(std::uint64_t seed, int tasks = 15, int uavs = 10, int ugvs = 5) {
  GeneratorOptions options;
  options.tasks = tasks;
  options.uavs = uavs;
  options.ugvs = ugvs;
  options.obstacles = 0;
  options.seed = seed;
  return generate_scenario(options);
}

inline TravelMatrices euclidean(const Instance& instance) { return travel_matrices(instance, DistanceModel::euclidean); }

}  // namespace rescueplan::heuristics::testing
