#pragma once
// The immutable view of an instance that the memetic search reads: per node demand and service time, per
// vehicle its routing profile (its kind's matrix, speed, range, payload), and granular neighbour lists.
// Built once; holds no penalty weights and no random state (those live in CostEvaluator and Rng).
// Nodes are matrix indices: 0 the base, task t is node t + 1.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/travel_matrices.h"
#include "heuristics/memetic/mission_route.h"
#include "heuristics/memetic/mission_score_cache.h"

namespace rescueplan::heuristics::memetic {

struct VehicleProfile {
  const DistanceMatrix* matrix = nullptr;
  std::size_t type = 0;  // index into Instance::vehicle_types()
  double speed_mps = 1.0;
  double range_m = 0.0;
  double payload_kg = 0.0;
  // matrix(i, j) == matrix(j, i) bit for bit for every pair: a task's insertion costs into a route can then be
  // read along the task's own row (SWAP*), the same numbers from one stretch of memory.
  bool symmetric = false;
};

class SearchData {
 public:
  // `neighbours`: per task, that many nearest other tasks by the smaller of the kinds' distances.
  // `mission`: the objective when routes are timed by the mission model (heuristics/route_score.h,
  // needs_mission_timing): each route is then scored by its best cut into sorties (mission_route.h).
  // `tie_rank`: per node, what orders equally close neighbours (empty: the node's own index), so that a
  // search of a renumbered copy (spatial_order.h) takes ties as the instance's own numbering does.
  SearchData(const Instance& instance, const TravelMatrices& travel, int neighbours,
             std::optional<Objective> mission = std::nullopt, std::span<const std::size_t> tie_rank = {});

  const Instance& instance() const { return *instance_; }
  bool mission() const { return mission_.has_value(); }
  Objective mission_objective() const { return mission_.value_or(Objective::makespan); }
  double max_priority() const { return max_priority_; }
  // score_mission_route of task nodes on a vehicle type: kept in a MissionScoreCache, else by a
  // MissionRouteScorer, which extends the labels of routes scored before with the same first tasks
  // (mission_route.h). A pure function of its arguments: neither changes a result.
  MissionRouteScore mission_score(std::size_t type, std::span<const std::size_t> nodes) const;
  // Tells the cache that mission_score(type, nodes) comes soon, so that its memory is read meanwhile; what
  // it returns (the look-up's hash, or nothing for a route the cache does not keep) is for the call.
  struct MissionLookup {
    bool kept = false;
    std::uint64_t hash = 0;
  };
  MissionLookup prefetch_mission_score(std::size_t type, std::span<const std::size_t> nodes) const;
  MissionRouteScore mission_score(std::size_t type, std::span<const std::size_t> nodes, MissionLookup lookup) const;

  std::size_t num_tasks() const { return demand_.size() - 1; }
  std::size_t num_vehicles() const { return vehicles_.size(); }
  std::size_t num_types() const { return type_counts_.size(); }
  double demand(std::size_t node) const { return demand_[node]; }
  double service(std::size_t node) const { return service_[node]; }
  const VehicleProfile& vehicle(std::size_t v) const { return vehicles_[v]; }
  const VehicleProfile& type_profile(std::size_t type) const { return type_profiles_[type]; }
  int type_count(std::size_t type) const { return type_counts_[type]; }
  // The vehicles of a type, in instance order.
  const std::vector<std::size_t>& vehicles_of_type(std::size_t type) const { return vehicles_of_type_[type]; }
  const std::vector<std::size_t>& neighbours(std::size_t node) const { return neighbours_[node]; }
  // The polar angle of a task around the base, in 1/65536 of a turn (0 for the base and for a task on it):
  // SWAP* compares the circle sectors of routes in these units (circle_sector.h).
  int angle(std::size_t node) const { return angle_[node]; }
  double max_demand() const { return max_demand_; }
  double max_distance() const { return max_distance_; }  // largest finite base-task distance over kinds
  double min_speed() const { return min_speed_; }

 private:
  std::vector<double> demand_, service_;
  std::vector<VehicleProfile> vehicles_, type_profiles_;
  std::vector<int> type_counts_;
  std::vector<std::vector<std::size_t>> vehicles_of_type_;
  std::vector<std::vector<std::size_t>> neighbours_;
  std::vector<int> angle_;
  double max_demand_ = 0.0, max_distance_ = 0.0, min_speed_ = 1.0, max_priority_ = 1.0;
  const Instance* instance_;
  std::optional<Objective> mission_;
  // Under the mission model; one per copy, so one per island.
  mutable std::optional<MissionRouteScorer> mission_scorer_;
  mutable std::optional<MissionScoreCache> mission_cache_;
};

}  // namespace rescueplan::heuristics::memetic
