#include "formulation/obvious_infeasibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "formulation/input_error.h"
#include "formulation/tolerance.h"

namespace rescueplan {
namespace {

// Relative slack on the capacity test, so that the rounding of a sum of demands never proves infeasible an
// instance whose demand equals the fleet's capacity.
constexpr double capacity_tolerance = 1e-9;

std::string fleet_capacity_reason(const Instance& instance) {
  double demand = 0.0;
  for (const Task& t : instance.tasks()) demand += t.demand_kg;
  double capacity = 0.0;
  for (const VehicleType& v : instance.vehicle_types()) capacity += v.count * v.payload_kg * v.sorties;
  if (!(demand > capacity * (1.0 + capacity_tolerance) + capacity_tolerance)) return {};
  return fmt::format("total demand {:g} kg exceeds what the whole fleet can carry, {:g} kg (count x payload x sorties "
                     "over the vehicle types)",
                     demand, capacity);
}

// Why type `type` cannot serve task `t` alone, or empty when it can (or when that cannot be judged).
std::string why_not_alone(const Instance& instance, const TravelMatrices& travel, const VehicleType& type, std::size_t t,
                          bool judge_range) {
  const Task& task = instance.tasks()[t];
  if (task.demand_kg > type.payload_kg) return fmt::format("payload {:g} kg", type.payload_kg);
  if (!judge_range) return {};
  const DistanceMatrix& m = travel.of(type.kind);
  const double trip = m(0, t + 1) + m(t + 1, 0);
  if (!std::isfinite(trip)) return fmt::format("unreachable by {}", to_string(type.kind));
  if (trip > type.range_m) return fmt::format("round trip {:.0f} m over range {:g} m", trip, type.range_m);
  return {};
}

}  // namespace

std::vector<double> earliest_arrivals(const Instance& instance, const TravelMatrices& travel) {
  const bool judge_range = !instance.fixed_distances().has_value();
  std::vector<double> earliest(instance.num_tasks(), std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < instance.num_tasks(); ++t)
    for (const VehicleType& type : instance.vehicle_types())
      if (type.count > 0 && why_not_alone(instance, travel, type, t, judge_range).empty())
        earliest[t] = std::min(earliest[t], travel.of(type.kind)(0, t + 1) / type.speed_mps);
  return earliest;
}

std::vector<std::string> obvious_infeasibility(const Instance& instance, const TravelMatrices& travel) {
  std::vector<std::string> reasons;
  if (std::string r = fleet_capacity_reason(instance); !r.empty()) reasons.push_back(std::move(r));
  const bool judge_range = !instance.fixed_distances().has_value();
  for (std::size_t t = 0; t < instance.num_tasks(); ++t) {
    std::string why;
    bool served = false;
    for (const VehicleType& type : instance.vehicle_types()) {
      if (type.count == 0) continue;
      const std::string no = why_not_alone(instance, travel, type, t, judge_range);
      if (no.empty()) {
        served = true;
        break;
      }
      why += (why.empty() ? "" : "; ") + type.name + ": " + no;
    }
    if (!served)
      reasons.push_back(fmt::format("task {} (demand {:g} kg) cannot be served by any vehicle type alone ({})",
                                    shortened(instance.tasks()[t].id, 60), instance.tasks()[t].demand_kg, why));
  }
  if (judge_range && instance.has_deadlines()) {
    const std::vector<double> earliest = earliest_arrivals(instance, travel);
    for (std::size_t t = 0; t < instance.num_tasks(); ++t) {
      const Task& task = instance.tasks()[t];
      if (std::isfinite(earliest[t]) && !within_limit(earliest[t], task.deadline_s))
        reasons.push_back(fmt::format("task {} has deadline {:g} s, but no vehicle can reach it before {:.1f} s, even "
                                      "on a direct trip from the base",
                                      shortened(task.id, 60), task.deadline_s, earliest[t]));
    }
  }
  return reasons;
}

}  // namespace rescueplan
