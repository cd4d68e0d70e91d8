#pragma once
// Test fixtures for the exact methods: small random scenarios whose payload and range bind, and a brute
// force that enumerates every assignment of tasks to vehicles and every visiting order.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "formulation/exact/labelling_pricer.h"
#include "formulation/objective.h"
#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact::testing {

struct Case {
  Instance instance;
  TravelMatrices travel;
};

// `tasks` tasks in a 2 km square, 1-3 UAVs (light payload, short range) and 1-2 UGVs (heavy, slow).
// perturb = false: Euclidean distances for both kinds. perturb = true: the ground matrix is the Euclidean one
// stretched by a random symmetric factor per pair (1 to 1.6), with some task-task pairs unreachable.
Case random_case(std::uint64_t seed, std::size_t tasks, bool perturb);

struct BruteValue {
  double makespan_s = 0.0;
  double distance_m = 0.0;
};

// The lexicographic optimum (objective first, the other as tie-break) over all assignments and orders;
// nullopt when no assignment respects payload and range.
std::optional<BruteValue> brute_force(const Instance& instance, const TravelMatrices& travel, Objective objective);

// The mission model on top of random_case(seed, tasks, perturb): priorities 9 / 3 / 1, a deadline on about
// half the tasks (0.9 to 3 times the fastest direct arrival, so that some cannot be met), 1-3 sorties per
// type and turnarounds of 0-300 s.
Case random_mission_case(std::uint64_t seed, std::size_t tasks, bool perturb);

struct MissionValue {
  double makespan_s = 0.0;
  double distance_m = 0.0;
  double latency_s = 0.0;
};

// The lexicographic optimum of each objective (makespan, distance, latency, indexed by the enum; ties as in
// formulation/objective.h) over every assignment of tasks to vehicles, every order of each vehicle's tasks and
// every cut of that order into at most its type's sorties, each timed by schedule_sorties and checked by
// schedule_violation; nullopt when nothing is feasible.
struct MissionOptima {
  std::optional<MissionValue> of[3];
};
// `tie_tolerance` > 0: values within that relative tolerance count as tied and the tie-break decides
// between them (with release times, plans that serve tasks at their releases in either order tie exactly,
// and each method would otherwise break the tie by its own rounding).
MissionOptima mission_brute_force(const Instance& instance, const TravelMatrices& travel, double tie_tolerance = 0.0);

// `count` subset-row cuts on random triples of `eligible` (at least three tasks) out of n, every other one
// with a limited memory (its three tasks and each other task with probability 0.4), the others with none;
// duals uniform in [0.05, 0.5] x `scale`. For the pricer's and the enumeration's tests against brute force.
std::vector<detail::SubsetRowDual> random_subset_rows(const std::vector<std::size_t>& eligible, std::size_t n,
                                                      int count, double scale, std::mt19937_64& gen);

}  // namespace rescueplan::exact::testing
