#pragma once
// The internal, mutable form of an assignment that the heuristics edit: one task-index route per vehicle of
// instance.vehicles(). Converted to the Assignment value at the end.

#include <cstddef>
#include <span>
#include <vector>

#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::heuristics {

using Routes = std::vector<std::vector<std::size_t>>;

inline const VehicleType& type_of(const Instance& instance, std::size_t vehicle) {
  return instance.vehicle_types()[instance.vehicles()[vehicle].type];
}

inline const DistanceMatrix& matrix_of(const Instance& instance, const TravelMatrices& travel, std::size_t vehicle) {
  return travel.of(type_of(instance, vehicle).kind);
}

// Added length when `task` goes before position `pos` of `route` (pos == size: at the end). +infinity
// when unreachable (never NaN).
double insertion_delta(const DistanceMatrix& m, std::span<const std::size_t> route, std::size_t pos, std::size_t task);

// Payload and range of `vehicle` hold for `route`; with several sorties or deadlines, some cut of the route
// into sorties keeps range and payload per sortie, the sortie count and every deadline.
bool route_fits(const Instance& instance, const TravelMatrices& travel, std::size_t vehicle,
                std::span<const std::size_t> route);

// Every route fits (coverage is not checked: the heuristics keep every task exactly once by construction).
bool all_routes_fit(const Instance& instance, const TravelMatrices& travel, const Routes& routes);

}  // namespace rescueplan::heuristics
