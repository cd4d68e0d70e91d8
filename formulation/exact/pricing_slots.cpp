#include "formulation/exact/pricing_slots.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/exact/bound_types.h"
#include "formulation/exact/serves_alone.h"

namespace rescueplan::exact::detail {

std::vector<TypeSlot> type_slots(const Instance& instance, const TravelMatrices& travel, std::size_t ng_size,
                                 bool distance_cost) {
  std::vector<TypeSlot> slots;
  const std::size_t n = instance.num_tasks();
  for (const VehicleType& type : instance.vehicle_types()) {
    if (type.count <= 0) continue;
    TypeSlot s;
    s.type = static_cast<std::size_t>(&type - instance.vehicle_types().data());
    s.closed = shortest_paths(travel.of(type.kind));
    s.max_routes = std::min(static_cast<double>(type.count) * type.sorties, static_cast<double>(n));
    slots.push_back(std::move(s));
    TypeSlot& slot = slots.back();
    PricingProblem& p = slot.problem;
    p.tasks = &instance.tasks();
    for (std::size_t t = 0; t < n; ++t)
      if (serves_alone(slot.closed, type.payload_kg, type.range_m, instance.tasks()[t], t)) p.eligible.push_back(t);
    p.speed_mps = type.speed_mps;
    p.payload_kg = type.payload_kg;
    p.range_m = type.range_m;
    p.duration_limit_s = std::numeric_limits<double>::infinity();
    p.distance_cost = distance_cost;
    p.ng_size = ng_size;
  }
  for (TypeSlot& slot : slots) {
    slot.problem.matrix = &travel.of(instance.vehicle_types()[slot.type].kind);
    slot.problem.return_lengths = &slot.closed;
    slot.neighbourhoods = ng_neighbourhoods(slot.problem);
  }
  return slots;
}

bool every_task_servable(const std::vector<TypeSlot>& slots, std::size_t n) {
  std::vector<bool> served(n, false);
  for (const TypeSlot& s : slots)
    for (std::size_t t : s.problem.eligible) served[t] = true;
  return std::all_of(served.begin(), served.end(), [](bool b) { return b; });
}

std::vector<double> route_limits(const std::vector<TypeSlot>& slots) {
  std::vector<double> limits;
  for (const TypeSlot& s : slots) limits.push_back(s.max_routes);
  return limits;
}

double artificial_route_cost(const std::vector<TypeSlot>& slots, std::size_t n) {
  double artificial = 1.0;
  for (std::size_t t = 0; t < n; ++t) {
    double trip = 0.0;
    for (const TypeSlot& s : slots)
      if (std::find(s.problem.eligible.begin(), s.problem.eligible.end(), t) != s.problem.eligible.end()) {
        const DistanceMatrix& m = *s.problem.matrix;
        trip = std::max(trip, std::isfinite(m(0, t + 1) + m(t + 1, 0)) ? m(0, t + 1) + m(t + 1, 0)
                                                                        : s.closed(0, t + 1) + s.closed(t + 1, 0));
      }
    artificial += trip;
  }
  return artificial * 10.0;
}

}  // namespace rescueplan::exact::detail
