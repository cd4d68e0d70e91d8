#pragma once
// Inter-vehicle separation: pairs of vehicles of the same kind closer than the safety distance at the same
// moment, away from the base. Motion is piecewise linear in time, from `times` where the plan has them, else
// at cruise speed with the service time spent at each task.

#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan::validation {

struct TimedPath {
  std::vector<geometry::Point> points;
  std::vector<double> times;  // non-decreasing, one per point
};

// The timeline a route implies. Routes whose vehicle or tasks are unknown give an empty path.
TimedPath timed_path(const Instance& instance, const Route& route);

// The least distance between two vehicles over the time both are more than `base_zone_m` from the base,
// computed exactly per linear piece; returns the time and distance of the closest approach below
// `threshold_m`, or nothing.
struct Approach {
  double time_s = 0.0;
  double distance_m = 0.0;
};
std::vector<Approach> close_approaches(const TimedPath& a, const TimedPath& b, geometry::Point base, double base_zone_m,
                                       double threshold_m);

}  // namespace rescueplan::validation
