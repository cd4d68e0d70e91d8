#pragma once
// Internal to column generation and branch-and-price: one pricing problem per vehicle type that has
// vehicles, with the most routes the type may fly, and what the masters built on them share.

#include <cstddef>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/exact/labelling_pricer.h"
#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact::detail {

struct TypeSlot {
  DistanceMatrix closed;  // closed under shortest paths: which tasks the type could serve at all
  PricingProblem problem;
  std::vector<std::vector<std::size_t>> neighbourhoods;
  double max_routes = 0.0;  // min(count x sorties, tasks)
  std::size_t type = 0;     // index into instance.vehicle_types()
};

// Routes cost their length when `distance_cost`, else nothing (the feasibility master). No duration limit.
std::vector<TypeSlot> type_slots(const Instance& instance, const TravelMatrices& travel, std::size_t ng_size,
                                 bool distance_cost);

// Whether some type could serve each task on a route of its own; if not, no plan exists.
bool every_task_servable(const std::vector<TypeSlot>& slots, std::size_t n);

std::vector<double> route_limits(const std::vector<TypeSlot>& slots);

// The price of the distance master's artificial columns: ten times the cost of covering every task by its
// own costliest round trip, so that they leave the master once real routes can cover. A bound from the
// Lagrangian value does not depend on it (that is the value of the master without them), only how soon it
// is strong.
double artificial_route_cost(const std::vector<TypeSlot>& slots, std::size_t n);

}  // namespace rescueplan::exact::detail
