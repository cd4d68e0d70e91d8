#pragma once
// Every feasible route of every vehicle type, as tables over task subsets: the columns of the
// set-partitioning model that the exact DP and the set-partitioning lower bound both read.
// A subset is a feasible route of a type when its load fits the payload and its optimal tour (Held-Karp,
// by the matrix of the type's kind) is finite and within range.

#include <cstddef>
#include <vector>

#include "formulation/exact/held_karp.h"
#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

struct TypeRoutes {
  std::size_t type = 0;            // index into instance.vehicle_types()
  int max_routes = 0;              // min(count, number of tasks): more routes than tasks never help
  std::vector<double> length_m;    // by task mask: the optimal tour length, +infinity when infeasible
  std::vector<double> duration_s;  // by task mask: length / speed + service times, +infinity when infeasible
};

class RouteTable {
 public:
  // Types with count 0 are left out. One Held-Karp table per distinct matrix (air and ground share one
  // when equal). Throws std::invalid_argument beyond held_karp_max_tasks tasks.
  RouteTable(const Instance& instance, const TravelMatrices& travel);

  std::size_t num_tasks() const { return n_; }
  TaskMask all_tasks() const { return static_cast<TaskMask>((std::size_t{1} << n_) - 1); }
  const std::vector<TypeRoutes>& types() const { return types_; }
  // An optimal visiting order of a route of types()[slot].
  std::vector<std::size_t> order(std::size_t slot, TaskMask s) const { return tours_[tour_of_[slot]].order(s); }
  // The tasks that lie on at least one feasible route of some type.
  TaskMask servable() const { return servable_; }

 private:
  std::size_t n_ = 0;
  std::vector<SubsetTours> tours_;
  std::vector<std::vector<double>> lengths_;  // by tours_ index, then mask
  std::vector<std::size_t> tour_of_;  // by slot: index into tours_
  std::vector<TypeRoutes> types_;
  TaskMask servable_ = 0;
};

}  // namespace rescueplan::exact
