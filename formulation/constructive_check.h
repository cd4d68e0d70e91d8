#pragma once
// A quick constructive assignment that shows a scenario can be served: used by the generator to reject
// infeasible draws and by `rescueplan check`. Not an optimiser: it only proves feasibility when it succeeds.

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan {

struct ConstructiveResult {
  bool feasible = false;
  std::string reason;                                // why not, when infeasible
  std::vector<std::vector<std::size_t>> routes;      // per vehicle (instance.vehicles()), task indices in order
};

// For each task, the vehicle types that could serve it alone: demand within payload and the round trip
// base -> task -> base within range, by that type's kind's distances.
std::vector<std::vector<std::size_t>> servable_types(const Instance& instance, const TravelMatrices& travel);

// Heaviest tasks first, each inserted where it adds the least distance among the routes (open or new) that
// stay within payload and range.
ConstructiveResult constructive_assignment(const Instance& instance, const TravelMatrices& travel);
ConstructiveResult constructive_assignment(const Instance& instance);  // geodesic distances

}  // namespace rescueplan
