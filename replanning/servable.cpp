#include "replanning/servable.h"

#include <algorithm>

#include "formulation/tolerance.h"

namespace rescueplan::replanning {
namespace {

// The geodesic from the base to the task when `v` carries its demand there and back within its range.
std::optional<double> reach_alone(const GeometryProfiles& geometry, geometry::Point base, const VehicleType& v, const Task& t) {
  if (v.count <= 0 || !within_limit(t.demand_kg, v.payload_kg)) return std::nullopt;
  const auto there = geometry.of(v.kind).paths().distance(base, t.position);
  if (!there || !within_limit(2.0 * *there, v.range_m)) return std::nullopt;
  return *there;
}

}  // namespace

std::vector<bool> servable_alone(const GeometryProfiles& geometry, geometry::Point base, const std::vector<VehicleType>& types,
                                 const std::vector<Task>& tasks) {
  std::vector<bool> out;
  for (const Task& t : tasks)
    out.push_back(std::any_of(types.begin(), types.end(), [&](const VehicleType& v) { return reach_alone(geometry, base, v, t).has_value(); }));
  return out;
}

std::optional<double> earliest_arrival_alone(const GeometryProfiles& geometry, geometry::Point base,
                                             const std::vector<VehicleType>& types, const Task& task) {
  std::optional<double> best;
  for (const VehicleType& v : types)
    if (const auto there = reach_alone(geometry, base, v, task)) {
      const double at = std::max(v.ready_s + *there / v.speed_mps, task.release_s);
      if (!best || at < *best) best = at;
    }
  return best;
}

}  // namespace rescueplan::replanning
