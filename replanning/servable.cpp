#include "replanning/servable.h"

#include <algorithm>

#include "formulation/tolerance.h"

namespace rescueplan::replanning {
namespace {

// The geodesic from the base to one task, searched at most once per vehicle kind: the fleet's types share
// two maps (a replan of 12 vehicles searched the same one 12 times per task).
class ReachFromBase {
 public:
  ReachFromBase(const GeometryProfiles& geometry, geometry::Point base, const Task& task)
      : geometry_(geometry), base_(base), task_(task) {}

  // The geodesic when `v` carries the task's demand there and back within its range.
  std::optional<double> by(const VehicleType& v) {
    if (v.count <= 0 || !within_limit(task_.demand_kg, v.payload_kg)) return std::nullopt;
    const std::size_t k = v.kind == VehicleKind::air ? 0 : 1;
    if (!searched_[k]) {
      there_[k] = geometry_.of(v.kind).paths().distance(base_, task_.position);
      searched_[k] = true;
    }
    if (!there_[k] || !within_limit(2.0 * *there_[k], v.range_m)) return std::nullopt;
    return there_[k];
  }

 private:
  const GeometryProfiles& geometry_;
  geometry::Point base_;
  const Task& task_;
  bool searched_[2] = {false, false};
  std::optional<double> there_[2];
};

}  // namespace

std::vector<bool> servable_alone(const GeometryProfiles& geometry, geometry::Point base, const std::vector<VehicleType>& types,
                                 const std::vector<Task>& tasks) {
  std::vector<bool> out;
  for (const Task& t : tasks) {
    ReachFromBase reach(geometry, base, t);
    out.push_back(std::any_of(types.begin(), types.end(), [&](const VehicleType& v) { return reach.by(v).has_value(); }));
  }
  return out;
}

std::optional<double> earliest_arrival_alone(const GeometryProfiles& geometry, geometry::Point base,
                                             const std::vector<VehicleType>& types, const Task& task) {
  std::optional<double> best;
  ReachFromBase reach(geometry, base, task);
  for (const VehicleType& v : types)
    if (const auto there = reach.by(v)) {
      const double at = std::max(v.ready_s + *there / v.speed_mps, task.release_s);
      if (!best || at < *best) best = at;
    }
  return best;
}

}  // namespace rescueplan::replanning
