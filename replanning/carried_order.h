#pragma once
// The order in which a vehicle out on a sortie serves the tasks whose supplies it carries, under the
// run's objective: weighted latency (the sum of priority x arrival), or the length of the way back to the
// base through them (makespan, distance). Exact, by dynamic programming over the subsets of the tasks
// (a leg's time weighs by the priorities of the tasks not yet reached, so the weighted latency adds up leg by
// leg), for up to max_carried_exact tasks; more keep their planned order, and so do tasks released after
// the vehicle may leave under the latency objective (a wait breaks that sum).
//
// The planned order is kept unless the best one is strictly better, flies within the range left in the
// sortie (or no further than the planned one), and makes no task late that the planned order reaches in
// time.

#include <cstddef>
#include <vector>

#include "formulation/geometry_profiles.h"
#include "formulation/instance.h"
#include "formulation/objective.h"

namespace rescueplan::replanning {

inline constexpr std::size_t max_carried_exact = 10;

struct CarriedLeg {
  geometry::Point from;   // where the vehicle is
  double from_s = 0.0;    // when it may leave there
  geometry::Point base;
  double speed_mps = 1.0;
  double range_left_m = 0.0;  // of the sortie it is out on
};

// A flight from `leg.from` through `tasks` in `order` and home: when it reaches each task (its service starts
// then; indexed like `tasks`, +infinity where there is no way) and how far it flies in all.
struct CarriedFlight {
  std::vector<double> arrival_s;
  double length_m = 0.0;
};
CarriedFlight fly_carried(const KindGeometry& geometry, const CarriedLeg& leg, const std::vector<Task>& tasks,
                          const std::vector<std::size_t>& order);

// A permutation of `tasks` (indices into it): the order to serve them in. `geometry` is the vehicle
// kind's on the map in force; every task must be reachable from `leg.from` on it.
std::vector<std::size_t> carried_order(const KindGeometry& geometry, const CarriedLeg& leg, const std::vector<Task>& tasks,
                                       Objective objective);

}  // namespace rescueplan::replanning
