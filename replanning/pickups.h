#pragma once
// Casualties served from spare supplies: a vehicle whose type leaves the base with its whole payload
// (`vehicle_types[].spare_supplies`) and is out on a sortie carries more than its sortie's tasks need, so it
// can serve a task of the pool on its way home instead of a vehicle that must first leave the base. A task
// is taken by the out vehicle that reaches it soonest, where that is sooner than any ready vehicle could
// reach it from the base, its spare supplies carry it, its sortie's range holds, no task it carries that was
// on time becomes late, and (weighted latency) what the task gains is more than the tasks it carries lose.
// Tasks are taken greedily, highest priority first; replan() keeps the pick-ups only where the whole
// replanned plan is better for them.

#include <cstddef>
#include <string>
#include <vector>

#include "formulation/geometry_profiles.h"
#include "formulation/instance.h"
#include "formulation/objective.h"
#include "replanning/carried_order.h"

namespace rescueplan::replanning {

struct OutVehicle {
  std::size_t vehicle = 0;  // index into the scenario's vehicles
  const KindGeometry* geometry = nullptr;
  CarriedLeg leg;           // from where it is now
  std::vector<Task> aboard;  // the tasks it will serve, in planned order
  double spare_kg = 0.0;    // its payload less what its sortie's tasks (served or aboard) use
};

struct Pickups {
  std::vector<std::string> taken;   // ids of the pool's tasks it takes, in the order taken
  std::vector<std::string> aboard;  // when it takes any: every task it then serves, in the order priced
};

// One per entry of `out`. `ready` are the vehicle types of the remaining problem (one per ready vehicle,
// with its ready time): the alternative.
std::vector<Pickups> choose_pickups(const std::vector<OutVehicle>& out, const std::vector<Task>& pool,
                                    const GeometryProfiles& map, geometry::Point base,
                                    const std::vector<VehicleType>& ready, Objective objective);

}  // namespace rescueplan::replanning
