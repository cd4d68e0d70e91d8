#pragma once
// What a task sequence costs for one vehicle type, by that type's travel matrix. Shared by every method,
// exact or heuristic, so that all of them measure a route the same way.

#include <span>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/instance.h"

namespace rescueplan {

// base -> tasks[0] -> ... -> base; `tasks` are 0-based task indices (matrix index task + 1). 0 when empty.
inline double route_length(const DistanceMatrix& m, std::span<const std::size_t> tasks) {
  if (tasks.empty()) return 0.0;
  double total = m(0, tasks.front() + 1) + m(tasks.back() + 1, 0);
  for (std::size_t i = 1; i < tasks.size(); ++i) total += m(tasks[i - 1] + 1, tasks[i] + 1);
  return total;
}

inline double route_load(const Instance& instance, std::span<const std::size_t> tasks) {
  double load = 0.0;
  for (std::size_t t : tasks) load += instance.tasks()[t].demand_kg;
  return load;
}

inline double route_service_time(const Instance& instance, std::span<const std::size_t> tasks) {
  double s = 0.0;
  for (std::size_t t : tasks) s += instance.tasks()[t].service_time_s;
  return s;
}

// Travel time at cruise speed plus service times.
inline double route_duration(const Instance& instance, const VehicleType& type, const DistanceMatrix& m,
                             std::span<const std::size_t> tasks) {
  return route_length(m, tasks) / type.speed_mps + route_service_time(instance, tasks);
}

}  // namespace rescueplan
