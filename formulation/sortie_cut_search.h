#pragma once
// best_sortie_cut's search (formulation/sortie_schedule.h) kept between calls, so that a search that times
// many routes (the memetic's local search and split) pays neither for allocation nor for the part of a route
// it has timed before. The labels with j tasks served depend only on the first j tasks, so a route that
// shares its first p tasks with the one searched last keeps their labels and extends only the rest.
// best_sortie_cut runs on this class: both give the same cut, bit for bit, by the same arithmetic.
//
// The labels are built column by column (tasks served), where best_sortie_cut once built them sortie by
// sortie; a front receives the same candidates in the same order either way (from fewer tasks served
// first, each front in its order), so it ends the same.

#include <cstddef>
#include <span>
#include <vector>

#include "core/distance_matrix.h"
#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/sortie_schedule.h"

namespace rescueplan {

class SortieCutSearch {
 public:
  // Starts an empty route for this type, matrix and objective (the references are kept).
  void reset(const Instance& instance, const VehicleType& type, const DistanceMatrix& m, Objective objective);

  // The route searched so far: 0-based task indices, matrix index task + 1.
  std::span<const std::size_t> tasks() const { return tasks_; }
  // Keeps the first `length` tasks and their labels (length <= tasks().size()).
  void truncate(std::size_t length);
  // Appends a task and computes the labels that serve it last.
  void push_back(std::size_t task);
  // Makes the route `tasks`, keeping what its common prefix with the current route allows.
  void assign(std::span<const std::size_t> tasks);

  // best_sortie_cut of tasks(): true with `out` the best cut, or false (out then unspecified). `out`'s
  // vectors are reused.
  bool best(SortieSchedule& out);

 private:
  // The sortie over tasks [start, j] as best_sortie_cut accumulates it, relative to the sortie's start.
  // Kept only while within payload and within range before the way back: a sortie that breaks either
  // cannot be extended (best_sortie_cut stopped there too).
  struct Sortie {
    double open_length = 0.0, travel_s = 0.0, load = 0.0, weight = 0.0, relative_latency = 0.0;
    double latest_start = 0.0;
    double length = 0.0, duration = 0.0;  // with the way back
    std::size_t start = 0;
    bool in_range = false;                // with the way back
  };
  struct Label {
    double finish_s = 0.0;
    double secondary = 0.0;
    double distance_m = 0.0;
    std::size_t served = 0;
    std::size_t parent = 0;  // index into store_; the root is its own parent
  };
  std::vector<std::size_t>& front(std::size_t sorties, std::size_t served) {
    return fronts_[served * (max_sorties_ + 1) + sorties];
  }
  void insert_pareto(std::vector<std::size_t>& front, const Label& candidate);
  // Tasks [first, last] as one sortie leaving the base at `start`, timed as schedule_sorties times them:
  // false when one is reached after its deadline. With release times a sortie's arrivals are no longer
  // its start plus offsets (an early vehicle waits), so labels are timed this way instead.
  bool time_sortie(std::size_t first, std::size_t last, double start, double& finish, double& latency) const;

  const Instance* instance_ = nullptr;
  const VehicleType* type_ = nullptr;
  const DistanceMatrix* m_ = nullptr;
  Objective objective_ = Objective::makespan;
  bool latency_ = false;
  bool releases_ = false;                   // some task is released after 0
  std::size_t max_sorties_ = 0;             // the type's count; 1: no labels (the route is timed as it is)
  std::vector<std::size_t> tasks_;
  // Row j: the sorties ending with task j that are kept, by start ascending, at [row_begin_[j], row_begin_[j + 1]).
  std::vector<Sortie> sorties_;
  std::vector<std::size_t> row_begin_;
  std::vector<std::vector<std::size_t>> fronts_;  // (served, sorties) -> label indices; kept for reuse
  std::vector<Label> store_;
  std::vector<std::size_t> store_size_;     // store_.size() once the labels serving j tasks were made
  std::vector<std::size_t> sizes_;          // best()'s cut of one label
  SortieSchedule candidate_;
};

}  // namespace rescueplan
