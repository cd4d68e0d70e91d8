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

  // The medical mission fields (docs/scenarios.md, "Mission scenarios"): triage priorities, deadlines for
  // part of the tasks, several sorties per vehicle with a turnaround at the base.
  bool mission = false;
  double critical_share = 0.2;      // priority 9, always a deadline
  double serious_share = 0.3;       // priority 3, a deadline for half of them; the rest minor, priority 1
  double deadline_factor_min = 2.5;  // a deadline is this ...
  double deadline_factor_max = 5.0;  // ... to this times the fastest direct trip from the base
  int uav_sorties = 4;
  int ugv_sorties = 3;
  double uav_turnaround_s = 300.0;  // battery swap
  double ugv_turnaround_s = 600.0;  // reload

  // Empty when valid, else what is wrong (Ceres' Options::IsValid habit).
  std::string invalid_reason() const;
};

// Draws scenarios until one is feasible for the fleet (a constructive assignment serves every task within
// payload and range, by the travel distances of each kind; for a mission, one task per sortie, earliest
// deadline first, meets every deadline within the sorties) and returns it. Throws std::invalid_argument after
// many failed draws (for example a fleet too small for the tasks).
Instance generate_scenario(const GeneratorOptions& options);

}  // namespace rescueplan
