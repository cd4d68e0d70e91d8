// Every allocation method on the paper's setup (Euclidean, no obstacles): feasible results, reproducible
// runs, recorded options, and the paper's ordering EGA <= Random on total distance.
#include <algorithm>
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "heuristics/genetic_algorithm.h"
#include "heuristics/kmeans_allocation.h"
#include "heuristics/random_allocation.h"
#include "heuristics/repair.h"
#include "paper_instances.h"

namespace rescueplan::heuristics {
namespace {

using testing::euclidean;
using testing::paper_instance;

// A short GA run keeps the suite fast; the defaults are exercised by the benchmark.
GaOptions quick_ga() {
  GaOptions o;
  o.population = 40;
  o.stop.max_generations = 60;
  return o;
}

EgaOptions quick_ega() {
  EgaOptions o;
  o.ga.population = 40;
  o.ga.stop.max_generations = 60;
  return o;
}

void expect_feasible(const Instance& instance, const TravelMatrices& travel, const SolveResult& r) {
  EXPECT_EQ(r.status, PlanStatus::feasible) << r.reason;
  const AssignmentCost cost = assignment_cost(instance, travel, r.assignment);
  EXPECT_TRUE(cost.feasible) << cost.reason;
  EXPECT_EQ(cost.total_distance_m, r.cost.total_distance_m);
}

class EveryMethod : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(EveryMethod, IsFeasibleOnThePapersSetup) {
  const Instance instance = paper_instance(GetParam());
  const TravelMatrices travel = euclidean(instance);
  ASSERT_EQ(instance.vehicles().size(), 15u);
  Rng rng(GetParam());
  expect_feasible(instance, travel, allocate_random(instance, travel, {}, rng));
  expect_feasible(instance, travel, allocate_kmeans(instance, travel, {}, rng));
  expect_feasible(instance, travel, allocate_ga(instance, travel, quick_ga(), rng).result);
  expect_feasible(instance, travel, allocate_ega(instance, travel, quick_ega(), rng).result);
}

INSTANTIATE_TEST_SUITE_P(Seeds, EveryMethod, ::testing::Values(1, 2, 3, 4, 5, 6, 7, 8));

TEST(Allocation, HeavyTasksGoToVehiclesThatCanCarryThem) {
  const Instance instance = paper_instance(3);
  const TravelMatrices travel = euclidean(instance);
  Rng rng(3);
  const SolveResult r = allocate_ega(instance, travel, quick_ega(), rng).result;
  for (std::size_t v = 0; v < r.assignment.routes.size(); ++v)
    for (std::size_t t : r.assignment.routes[v])
      EXPECT_LE(instance.tasks()[t].demand_kg, type_of(instance, v).payload_kg);
}

TEST(Allocation, SameSeedSameResultBitForBit) {
  const Instance instance = paper_instance(4);
  const TravelMatrices travel = euclidean(instance);
  auto run_ega = [&] {
    Rng rng(99);
    return allocate_ega(instance, travel, quick_ega(), rng);
  };
  const EvolutionResult a = run_ega(), b = run_ega();
  EXPECT_EQ(a.result.assignment.routes, b.result.assignment.routes);
  EXPECT_EQ(a.convergence, b.convergence);  // exact doubles
  EXPECT_EQ(a.result.cost.total_distance_m, b.result.cost.total_distance_m);

  for (int k = 0; k < 2; ++k) {
    Rng r1(5), r2(5);
    if (k == 0) {
      EXPECT_EQ(allocate_random(instance, travel, {}, r1).assignment.routes,
                allocate_random(instance, travel, {}, r2).assignment.routes);
    } else {
      EXPECT_EQ(allocate_kmeans(instance, travel, {}, r1).assignment.routes,
                allocate_kmeans(instance, travel, {}, r2).assignment.routes);
    }
  }
  Rng g1(6), g2(6);
  EXPECT_EQ(allocate_ga(instance, travel, quick_ga(), g1).convergence,
            allocate_ga(instance, travel, quick_ga(), g2).convergence);
}

TEST(Allocation, EgaIsNoLongerThanRandomOverFixedSeeds) {
  // A statistical claim made deterministic: on each of eight fixed instances and seeds the EGA's total
  // distance is at most Random's, and on average well below it.
  double ega_sum = 0.0, random_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Instance instance = paper_instance(seed);
    const TravelMatrices travel = euclidean(instance);
    Rng r1(seed), r2(seed);
    const double random = allocate_random(instance, travel, {}, r1).cost.total_distance_m;
    const double ega = allocate_ega(instance, travel, quick_ega(), r2).result.cost.total_distance_m;
    EXPECT_LE(ega, random) << "seed " << seed;
    ega_sum += ega;
    random_sum += random;
  }
  EXPECT_LT(ega_sum, 0.8 * random_sum);
}

TEST(Allocation, ConvergenceIsRecordedPerGenerationAndNeverRises) {
  const Instance instance = paper_instance(2);
  const TravelMatrices travel = euclidean(instance);
  Rng rng(2);
  const EvolutionResult r = allocate_ega(instance, travel, quick_ega(), rng);
  EXPECT_EQ(r.generations, 60);
  EXPECT_EQ(r.stop_reason, "max_generations");
  ASSERT_EQ(r.convergence.size(), 61u);
  ASSERT_EQ(r.generation_best.size(), 61u);
  for (std::size_t g = 1; g < r.convergence.size(); ++g) EXPECT_LE(r.convergence[g], r.convergence[g - 1]);
  // With elites the population's best is the best so far.
  EXPECT_EQ(r.generation_best, r.convergence);
  EXPECT_EQ(r.convergence.back(), r.result.cost.total_distance_m);
  EXPECT_EQ(r.evaluations, 40 + 60 * (40 - 4));  // elites (10 % of 40) are not re-evaluated
}

TEST(Allocation, StallStopsEarly) {
  const Instance instance = paper_instance(2);
  const TravelMatrices travel = euclidean(instance);
  EgaOptions o = quick_ega();
  o.ga.stop.max_generations = 100000;
  o.ga.stop.stall_generations = 15;
  Rng rng(2);
  const EvolutionResult r = allocate_ega(instance, travel, o, rng);
  EXPECT_EQ(r.stop_reason, "stall");
  EXPECT_LT(r.generations, 100000);
}

TEST(Allocation, MakespanObjectiveOptimisesMakespan) {
  const Instance instance = paper_instance(5);
  const TravelMatrices travel = euclidean(instance);
  EgaOptions by_makespan = quick_ega(), by_distance = quick_ega();
  by_makespan.ga.objective = Objective::makespan;
  Rng r1(8), r2(8);
  const EvolutionResult m = allocate_ega(instance, travel, by_makespan, r1);
  const EvolutionResult d = allocate_ega(instance, travel, by_distance, r2);
  expect_feasible(instance, travel, m.result);
  EXPECT_EQ(m.convergence.back(), m.result.cost.makespan_s);
  EXPECT_LE(m.result.cost.makespan_s, d.result.cost.makespan_s);
}

TEST(Allocation, EveryOptionIsRecorded) {
  const Instance instance = paper_instance(1);
  const TravelMatrices travel = euclidean(instance);
  EgaOptions o = quick_ega();
  o.ga.seed = 17;
  Rng rng(17);
  const SolveResult r = allocate_ega(instance, travel, o, rng).result;
  for (const char* key : {"allocation", "objective", "seed", "ega.population", "ega.tournament_size", "ega.crossover_rate",
                          "ega.mutation_rate", "ega.alpha", "ega.elite_percent", "ega.repair", "ega.max_generations",
                          "ega.time_limit_s", "ega.stall_generations", "ega.penalty_per_kg", "ega.penalty_per_m",
                          "ega.penalty_per_violation"})
    EXPECT_NE(find_method(r.method, key), nullptr) << key;
  EXPECT_EQ(std::get<std::string>(*find_method(r.method, "allocation")), "ega");
  EXPECT_EQ(std::get<std::int64_t>(*find_method(r.method, "seed")), 17);
}

TEST(Allocation, InvalidOptionsSayWhy) {
  GaOptions g;
  EXPECT_EQ(g.invalid_reason(), "");
  g.population = 1;
  EXPECT_NE(g.invalid_reason(), "");
  EgaOptions e;
  EXPECT_EQ(e.invalid_reason(), "");
  e.elite_percent = 100.0;
  EXPECT_NE(e.invalid_reason(), "");
  e = {};
  e.ga.crossover_rate = 1.5;
  EXPECT_NE(e.invalid_reason(), "");
  KMeansOptions k;
  k.max_iterations = 0;
  EXPECT_NE(k.invalid_reason(), "");
  const Instance instance = paper_instance(1);
  const TravelMatrices travel = euclidean(instance);
  Rng rng(1);
  EXPECT_THROW(allocate_ga(instance, travel, g, rng), std::invalid_argument);
  EXPECT_THROW(allocate_kmeans(instance, travel, k, rng), std::invalid_argument);
}

TEST(Allocation, EgaMutationDecays) {
  EXPECT_DOUBLE_EQ(adaptive_mutation_rate(0.5, 3.0, 0, 100), 0.5);
  EXPECT_DOUBLE_EQ(adaptive_mutation_rate(0.5, 3.0, 100, 100), 0.5 * std::exp(-3.0));
  EXPECT_DOUBLE_EQ(adaptive_mutation_rate(0.5, 0.0, 50, 100), 0.5);
}

// One UGV of 50 kg and two tasks of 30 kg: nobody can serve both, and every method says so.
Instance overloaded_instance() {
  Instance::Data d;
  d.name = "overloaded";
  d.bounds = {{-1000, -1000}, {1000, 1000}};
  d.tasks = {{"T1", {100, 0}, 30.0, 0.0}, {"T2", {0, 100}, 30.0, 0.0}};
  d.vehicle_types = {{"ugv", VehicleKind::ground, 1, 8.333, 25000.0, 50.0, 1.0, 0.0}};
  return Instance(d);
}

TEST(Allocation, ImpossiblePayloadIsReportedInfeasible) {
  const Instance instance = overloaded_instance();
  const TravelMatrices travel = euclidean(instance);
  Rng rng(1);
  const SolveResult random = allocate_random(instance, travel, {}, rng);
  EXPECT_EQ(random.status, PlanStatus::infeasible);
  EXPECT_NE(random.reason.find("payload"), std::string::npos) << random.reason;
  const SolveResult kmeans = allocate_kmeans(instance, travel, {}, rng);
  EXPECT_EQ(kmeans.status, PlanStatus::infeasible);
  EXPECT_FALSE(kmeans.reason.empty());
  const SolveResult ega = allocate_ega(instance, travel, quick_ega(), rng).result;
  EXPECT_EQ(ega.status, PlanStatus::infeasible);
  EXPECT_FALSE(ega.cost.feasible);
  // Every task is still served exactly once.
  std::size_t served = 0;
  for (const auto& r : ega.assignment.routes) served += r.size();
  EXPECT_EQ(served, 2u);
}

TEST(Repair, FixesPayloadAndRangeWhenPossible) {
  const Instance instance = paper_instance(6);
  const TravelMatrices travel = euclidean(instance);
  // Everything on the first UAV: far over payload and range.
  Routes routes(instance.vehicles().size());
  routes[0].resize(instance.num_tasks());
  std::iota(routes[0].begin(), routes[0].end(), std::size_t{0});
  EXPECT_FALSE(all_routes_fit(instance, travel, routes));
  EXPECT_TRUE(repair_routes(instance, travel, routes));
  EXPECT_TRUE(assignment_cost(instance, travel, Assignment{routes, {}}).feasible);
}

}  // namespace
}  // namespace rescueplan::heuristics

namespace rescueplan::heuristics {
namespace {

TEST(Allocation, AGenerousTimeLimitChangesNothing) {
  // The clock may end a run but never alter it: a limit that is not hit gives the same run bit for bit.
  const Instance instance = paper_instance(7);
  const TravelMatrices travel = euclidean(instance);
  EgaOptions limited = quick_ega();
  limited.ga.stop.time_limit_s = 1e6;
  Rng r1(3), r2(3);
  const EvolutionResult a = allocate_ega(instance, travel, quick_ega(), r1);
  const EvolutionResult b = allocate_ega(instance, travel, limited, r2);
  EXPECT_EQ(a.convergence, b.convergence);
  EXPECT_EQ(a.result.assignment.routes, b.result.assignment.routes);
  EXPECT_EQ(b.stop_reason, "max_generations");
}

TEST(Allocation, UnreachableTasksGoToTheKindThatCanReachThem) {
  // Task T2 cannot be reached on the ground (+infinity in the ground matrix): every method puts it on the UAV.
  Instance::Data d;
  d.name = "unreachable";
  d.bounds = {{-5000, -5000}, {5000, 5000}};
  d.tasks = {{"T1", {1000, 0}, 1.0, 0.0}, {"T2", {0, 1000}, 1.0, 0.0}, {"T3", {-1000, 0}, 20.0, 0.0}};
  d.vehicle_types = {{"uav", VehicleKind::air, 1, 16.667, 15000.0, 5.0, 1.0, 0.0},
                     {"ugv", VehicleKind::ground, 1, 8.333, 25000.0, 50.0, 1.0, 0.0}};
  const Instance instance(d);
  TravelMatrices travel = euclidean(instance);
  for (std::size_t i = 0; i < 4; ++i) {
    if (i == 2) continue;
    travel.ground(i, 2) = travel.ground(2, i) = DistanceMatrix::unreachable;
  }
  Rng rng(1);
  const std::vector<SolveResult> results{allocate_random(instance, travel, {}, rng),
                                         allocate_kmeans(instance, travel, {}, rng),
                                         allocate_ga(instance, travel, quick_ga(), rng).result,
                                         allocate_ega(instance, travel, quick_ega(), rng).result};
  for (const SolveResult& r : results) {
    EXPECT_EQ(r.status, PlanStatus::feasible) << r.reason;
    EXPECT_NE(std::find(r.assignment.routes[0].begin(), r.assignment.routes[0].end(), 1u), r.assignment.routes[0].end());
    EXPECT_TRUE(std::isfinite(r.cost.total_distance_m));
  }
}

}  // namespace
}  // namespace rescueplan::heuristics
