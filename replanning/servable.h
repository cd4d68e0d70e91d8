#pragma once
// Which tasks some vehicle could still serve alone: a remaining problem holding one that none can (beyond
// every range by the geodesic among the obstacles now in force, or heavier than every payload) has no
// plan at all, and the methods would then return none; such tasks fail, named, and the rest is planned.

#include <optional>
#include <vector>

#include "formulation/geometry_profiles.h"
#include "formulation/instance.h"

namespace rescueplan::replanning {

// One flag per task: some type of `types` carries its demand and flies from `base` there and back within
// its range. `geometry` is the map's (its obstacles in force); the tasks need not be in its instance.
std::vector<bool> servable_alone(const GeometryProfiles& geometry, geometry::Point base, const std::vector<VehicleType>& types,
                                 const std::vector<Task>& tasks);

// The earliest any type of `types` that can serve `task` alone (as above) reaches it: leaving `base` the
// moment it is ready, straight there by the geodesic. Nothing when no type can serve it. Only those types
// count: a deadline a light drone could meet is no use to a task it cannot carry.
std::optional<double> earliest_arrival_alone(const GeometryProfiles& geometry, geometry::Point base,
                                             const std::vector<VehicleType>& types, const Task& task);

}  // namespace rescueplan::replanning
