#pragma once
// Random scenarios of the paper's setup (Section 5.1), documented in docs/scenarios.md.

#include <cstdint>
#include <string>

#include "core/random.h"
#include "formulation/instance.h"

namespace rescueplan {

struct GeneratorOptions {
  int tasks = 15;
  int uavs = 10;
  int ugvs = 5;
  int obstacles = 5;
  std::uint64_t seed = 1;
  std::string name;  // default "generated-<tasks>-s<seed>"

  double half_width_m = 10000.0;     // the 20 km x 20 km map centred on the base
  double task_min_radius_m = 1000.0;  // tasks in an annulus around the base ...
  double task_max_radius_m = 7000.0;  // ... within the paper's implied 7-8 km
  double obstacle_max_radius_m = 8000.0;  // obstacle centres near enough to matter
  double heavy_share = 0.3;               // tasks only a UGV can carry
  double safety_distance_m = 50.0;
  double ugv_min_turn_radius_m = 0.0;  // the paper's vehicles have no turn limit; > 0 for drivable-path studies

  // Empty when valid, else what is wrong (Ceres' Options::IsValid habit).
  std::string invalid_reason() const;
};

// Draws scenarios until one is feasible for the fleet (a constructive assignment serves every task within
// payload and range, by the travel distances of each kind) and returns it. Throws std::invalid_argument after
// many failed draws (for example a fleet too small for the tasks).
Instance generate_scenario(const GeneratorOptions& options);

}  // namespace rescueplan
