// The memetic solver under the mission model (sorties, deadlines, the latency objective): never a plan
// claimed feasible with a late task, and the optimum of a brute force on small random mission scenarios.

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/assignment.h"
#include "formulation/sortie_schedule.h"
#include "heuristics/memetic/memetic.h"
#include "memetic_fixtures.h"

namespace rescueplan::heuristics::memetic {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

MemeticOptions iterations(Objective objective, std::int64_t n) {
  MemeticOptions o = testing::after_offspring(objective, n);
  o.initial_individuals = 20;
  return o;
}

// The optimum over every assignment of tasks to vehicles and every visiting order, each route cut by
// best_sortie_cut (exact for its order): per type and task subset the best order by enumeration, then the
// best distribution of subsets over the vehicles. +infinity when nothing keeps every limit and deadline.
double brute_force_optimum(const Instance& inst, const TravelMatrices& tm, Objective objective) {
  const std::size_t n = inst.num_tasks();
  const std::size_t subsets = std::size_t{1} << n;
  const auto& types = inst.vehicle_types();
  std::vector<std::vector<double>> best(types.size(), std::vector<double>(subsets, inf));
  for (std::size_t k = 0; k < types.size(); ++k) {
    best[k][0] = 0.0;
    for (std::size_t mask = 1; mask < subsets; ++mask) {
      std::vector<std::size_t> order;
      for (std::size_t t = 0; t < n; ++t)
        if (mask >> t & 1) order.push_back(t);
      do {
        if (auto cut = best_sortie_cut(inst, types[k], tm.of(types[k].kind), order, objective))
          best[k][mask] = std::min(best[k][mask], route_objective(*cut, objective));
      } while (std::next_permutation(order.begin(), order.end()));
    }
  }
  const bool bottleneck = objective == Objective::makespan;
  std::vector<double> served(subsets, inf);  // by the vehicles so far
  served[0] = 0.0;
  for (const Vehicle& v : inst.vehicles()) {
    std::vector<double> next = served;
    for (std::size_t mask = 1; mask < subsets; ++mask)
      for (std::size_t sub = mask; sub != 0; sub = (sub - 1) & mask) {
        const double a = served[mask ^ sub], b = best[v.type][sub];
        next[mask] = std::min(next[mask], bottleneck ? std::max(a, b) : a + b);
      }
    served = std::move(next);
  }
  return served[subsets - 1];
}

// A route's mission score agrees with best_sortie_cut, and an infeasible route always carries an excess.
TEST(MemeticMission, RouteScoreMatchesTheBestCut) {
  int infeasible = 0, checked = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const std::optional<Instance> inst = testing::small_mission(seed, 7);
    if (!inst) continue;
    const TravelMatrices tm = testing::euclidean(*inst);
    const SearchData data(*inst, tm, 5, Objective::latency);
    Rng rng(seed);
    for (int k = 0; k < 20; ++k) {
      const auto routes = testing::random_routes(data, rng);
      for (std::size_t v = 0; v < routes.size(); ++v) {
        const VehicleType& type = inst->vehicle_types()[inst->vehicles()[v].type];
        std::vector<std::size_t> tasks;
        for (std::size_t node : routes[v]) tasks.push_back(node - 1);
        const auto cut = best_sortie_cut(*inst, type, tm.of(type.kind), tasks, Objective::latency);
        const MissionRouteScore& score = data.mission_score(inst->vehicles()[v].type, routes[v]);
        ++checked;
        ASSERT_EQ(score.feasible, cut.has_value());
        if (cut) {
          EXPECT_DOUBLE_EQ(score.weighted_latency_s, cut->weighted_latency_s);
          EXPECT_DOUBLE_EQ(score.duration_s, cut->duration_s);
          EXPECT_EQ(score.load_excess_kg + score.time_excess_m, 0.0);
        } else {
          ++infeasible;
          EXPECT_GT(score.load_excess_kg + score.time_excess_m, 0.0);
        }
      }
    }
  }
  EXPECT_GT(infeasible, 0);
  EXPECT_GT(infeasible, checked / 10) << "random routes should often break a limit or deadline";
}

// Tasks 4 to 7, seeds 1 to 24, latency and makespan, 100 offspring: the generator's tight-fleet scenarios.
TEST(MemeticMission, NeverFeasibleWithALateTaskAndMostlyOptimal) {
  int scenarios = 0, latency_optimal = 0, makespan_optimal = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const int tasks = 4 + static_cast<int>(seed % 4);
    const std::optional<Instance> inst = testing::small_mission(seed, tasks);
    if (!inst) continue;
    ++scenarios;
    const TravelMatrices tm = testing::euclidean(*inst);
    for (Objective objective : {Objective::latency, Objective::makespan}) {
      const double optimum = brute_force_optimum(*inst, tm, objective);
      Rng rng(seed);
      const SolveResult r = solve_memetic(*inst, tm, iterations(objective, 100), rng);
      const AssignmentCost check = assignment_cost(*inst, tm, r.assignment);
      if (r.status == PlanStatus::feasible) {
        EXPECT_TRUE(check.feasible) << check.reason << " seed " << seed;
        EXPECT_EQ(check.late_tasks, 0) << "seed " << seed;
      }
      if (!std::isfinite(optimum)) {
        EXPECT_NE(r.status, PlanStatus::feasible) << "seed " << seed;
        continue;
      }
      ASSERT_EQ(r.status, PlanStatus::feasible) << r.reason << " seed " << seed << " " << to_string(objective);
      const double got = objective_value(r.cost, objective);
      EXPECT_GE(got, optimum * (1.0 - 1e-9)) << "seed " << seed;  // the brute force is the optimum
      if (got <= optimum * (1.0 + 1e-9)) ++(objective == Objective::latency ? latency_optimal : makespan_optimal);
    }
  }
  // Measured: the generator gives all 24 scenarios, and the solver reaches the optimum on 24 of 24 for latency
  // and 24 of 24 for makespan (docs/heuristics.md, "Memetic"); two misses per objective are tolerated.
  EXPECT_EQ(scenarios, 24);
  EXPECT_GE(latency_optimal, scenarios - 2) << scenarios << " scenarios";
  EXPECT_GE(makespan_optimal, scenarios - 2) << scenarios << " scenarios";
  std::printf("mission: %d scenarios, latency optimal %d, makespan optimal %d\n", scenarios, latency_optimal,
              makespan_optimal);
}

}  // namespace
}  // namespace rescueplan::heuristics::memetic
