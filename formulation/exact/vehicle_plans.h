#pragma once
// The mission model's columns for the exact DP (docs/exact.md, "Sorties, deadlines and latency"): per
// vehicle type and task subset S, the best ways one vehicle can serve exactly S in at most its type's
// sorties, each sortie within range and payload, every task reached by its deadline, timed by the rule of
// formulation/sortie_schedule.h. Vehicles never interact, so the fleet's optimum is a partition of the
// tasks into such single-vehicle plans, which the exact DP combines.
//
// Two levels, both exact:
// 1. Sorties: a DP over (tasks visited, last task) with labels (length, time since the sortie's start,
//    weighted latency since its start, slack) kept Pareto-optimal, where slack is the latest start at which
//    every deadline of the sortie still holds. Closing a label at the base gives one sortie option.
// 2. Vehicles: a DP over (tasks served, sorties flown) with labels (finish time, cost) kept Pareto-optimal;
//    a sortie option of R extends a label when its slack admits the start (the label's finish plus the
//    turnaround). A later finish never helps what follows (deadlines, later arrivals), and the sortie order
//    is enumerated, which latency and deadlines need.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "formulation/exact/held_karp.h"
#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

// One plan of one vehicle for one subset: the objective's additive part (distance for makespan and
// distance, weighted latency for latency) and its duration (back at the base after its last sortie).
struct VehiclePlan {
  double cost = 0.0;
  double duration_s = 0.0;
  std::uint32_t label = 0;  // internal: where to read the plan back
};

struct TypePlans {
  std::size_t type = 0;  // index into instance.vehicle_types()
  int max_vehicles = 0;  // min(count, number of tasks)
  // By task mask: for makespan, every plan not dominated in (duration, distance), by increasing duration;
  // for distance and latency, the one plan least in (cost, duration). Empty: no vehicle of the type can
  // serve exactly that subset. Mask 0 holds the empty plan.
  std::vector<std::vector<VehiclePlan>> plans;
};

// The most tasks the mission DP takes: its label stores grow as 2^n n.
inline constexpr std::size_t vehicle_plans_max_tasks = 16;

class VehiclePlans {
 public:
  // Types with count 0 are left out. Throws std::invalid_argument beyond vehicle_plans_max_tasks tasks.
  VehiclePlans(const Instance& instance, const TravelMatrices& travel, Objective objective);

  std::size_t num_tasks() const { return n_; }
  const std::vector<TypePlans>& types() const { return types_; }
  // The tasks that lie in at least one feasible plan of some type.
  TaskMask servable() const { return servable_; }

  // The visiting order and the tasks per sortie of `plan`, a plan of types()[slot].
  void read_back(std::size_t slot, const VehiclePlan& plan, std::vector<std::size_t>& route,
                 std::vector<std::size_t>& sortie_sizes) const;

  // Internal label stores, one per type slot (public only so that the .cpp's helpers can fill them).
  struct SortieLabel {
    double length_m, time_s, latency_s, slack_s;
    std::uint32_t parent;  // the label before it, or `root`
    std::uint8_t last;     // the task it ends at
  };
  struct SortieOption {
    double length_m, duration_s, latency_s, slack_s, weight;
    std::uint32_t label;  // its last sortie label
  };
  struct PlanLabel {
    double finish_s, cost, distance_m;
    std::uint32_t parent;  // the plan before its last sortie, or `root`
    TaskMask sortie;       // the tasks of its last sortie
    std::uint32_t option;  // index into that sortie's options
  };
  struct Store {
    std::vector<SortieLabel> sortie_labels;
    std::vector<std::vector<SortieOption>> options;  // by sortie mask
    std::vector<PlanLabel> plan_labels;
  };
  static constexpr std::uint32_t root = 0xffffffffu;

 private:
  std::size_t n_ = 0;
  std::vector<TypePlans> types_;
  std::vector<Store> stores_;
  TaskMask servable_ = 0;
};

}  // namespace rescueplan::exact
