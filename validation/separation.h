#pragma once
// Inter-vehicle separation: pairs of vehicles of the same kind closer than the safety distance at the same
// moment, away from the base. Motion is piecewise linear in time, from `times` where the plan has them, else
// at cruise speed with the service time spent at each task.

#include <cstddef>
#include <utility>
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

// The pairs (i < j) of `paths` that may come closer than `threshold_m` at some moment when both are more
// than `base_zone_m` from the base: every pair for which close_approaches finds anything, and usually few
// others. Each path is cut into pieces at most half a grid cell across; two pieces are compared only when
// they share a cell (their boxes grown by half the threshold) and their time spans overlap. Time and memory
// linear in the total number of points (plus the pairs found), where comparing all pairs grew with
// vehicles x points and took minutes at 1,000 tasks.
std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(const std::vector<const TimedPath*>& paths,
                                                                 geometry::Point base, double base_zone_m,
                                                                 double threshold_m);

// The pairs the validator compares with close_approaches: every pair (i < j) while the paths are few and
// short, where walking each pair costs less than cutting every path into grid pieces (whose number grows
// with the paths' length, not their points: a replan of 12 routes spent a quarter of its time there), else
// candidate_pairs. Either way a superset of the pairs that come closer than `threshold_m`.
std::vector<std::pair<std::size_t, std::size_t>> pairs_to_compare(const std::vector<const TimedPath*>& paths,
                                                                  geometry::Point base, double base_zone_m,
                                                                  double threshold_m);

}  // namespace rescueplan::validation
