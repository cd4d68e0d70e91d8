#pragma once
// Internal to the lower bounds: the one test of whether a vehicle type could serve a task at all.

#include <cmath>
#include <cstddef>

#include "core/distance_matrix.h"
#include "formulation/instance.h"

namespace rescueplan::exact::detail {

// Whether a vehicle of this payload and range can serve task t (matrix index t + 1) on a route of its own.
// On a matrix closed under shortest paths the round trip is the shortest route through t, so when this is
// false no route of such a vehicle serves t.
inline bool serves_alone(const DistanceMatrix& closed, double payload_kg, double range_m, const Task& task, std::size_t t) {
  const double trip = closed(0, t + 1) + closed(t + 1, 0);
  return task.demand_kg <= payload_kg && std::isfinite(trip) && trip <= range_m;
}

}  // namespace rescueplan::exact::detail
