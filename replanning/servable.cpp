#include "replanning/servable.h"

#include "formulation/tolerance.h"

namespace rescueplan::replanning {

std::vector<bool> servable_alone(const GeometryProfiles& geometry, geometry::Point base, const std::vector<VehicleType>& types,
                                 const std::vector<Task>& tasks) {
  std::vector<bool> out;
  for (const Task& t : tasks) {
    bool ok = false;
    for (const VehicleType& v : types) {
      if (ok || v.count <= 0 || !within_limit(t.demand_kg, v.payload_kg)) continue;
      const auto there = geometry.of(v.kind).paths().distance(base, t.position);
      ok = there && within_limit(2.0 * *there, v.range_m);
    }
    out.push_back(ok);
  }
  return out;
}

}  // namespace rescueplan::replanning
