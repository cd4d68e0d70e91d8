// CMA-ES sequencing over random keys: never longer than the input, optimal on small routes (brute force).
#include "heuristics/sequencing.h"

#include <algorithm>
#include <chrono>
#include <numeric>

#include <gtest/gtest.h>

#include "formulation/route_cost.h"
#include "heuristics/genetic_algorithm.h"
#include "heuristics/random_allocation.h"
#include "paper_instances.h"

namespace rescueplan::heuristics {
namespace {

using testing::euclidean;
using testing::paper_instance;

double brute_force_length(const DistanceMatrix& m, std::vector<std::size_t> tasks) {
  std::sort(tasks.begin(), tasks.end());
  double best = route_length(m, tasks);
  while (std::next_permutation(tasks.begin(), tasks.end())) best = std::min(best, route_length(m, tasks));
  return best;
}

// A random symmetric Euclidean matrix over a base and n points in a 10 km square.
DistanceMatrix random_matrix(std::size_t n, Rng& rng) {
  std::vector<Point> p(n + 1);
  for (auto& q : p) q = {rng.uniform(-5000, 5000), rng.uniform(-5000, 5000)};
  DistanceMatrix m(n + 1);
  for (std::size_t i = 0; i <= n; ++i)
    for (std::size_t j = 0; j <= n; ++j) m(i, j) = geometry::distance(p[i], p[j]);
  return m;
}

TEST(Sequencing, FindsTheOptimumOfSmallRoutes) {
  Rng rng(2024);
  for (std::size_t n = 2; n <= 7; ++n)
    for (int k = 0; k < 6; ++k) {
      const DistanceMatrix m = random_matrix(n, rng);
      std::vector<std::size_t> route(n);
      std::iota(route.begin(), route.end(), std::size_t{0});
      rng.shuffle(route);
      const RouteSequence s = sequence_route(m, route, {}, rng);
      EXPECT_NEAR(s.length_after, brute_force_length(m, route), 1e-6) << "n " << n << " case " << k;
      EXPECT_DOUBLE_EQ(s.length_after, route_length(m, s.tasks));
      auto sorted = s.tasks;
      std::sort(sorted.begin(), sorted.end());
      auto expected = route;
      std::sort(expected.begin(), expected.end());
      EXPECT_EQ(sorted, expected);
    }
}

TEST(Sequencing, FindsTheOptimumOnAsymmetricMatrices) {
  Rng rng(77);
  for (int k = 0; k < 6; ++k) {
    DistanceMatrix m(8);
    for (std::size_t i = 0; i < 8; ++i)
      for (std::size_t j = 0; j < 8; ++j) m(i, j) = i == j ? 0.0 : rng.uniform(100.0, 5000.0);
    const std::vector<std::size_t> route{3, 0, 6, 2, 5, 1, 4};
    EXPECT_NEAR(sequence_route(m, route, {}, rng).length_after, brute_force_length(m, route), 1e-6) << k;
  }
}

TEST(Sequencing, NeverLengthensARouteAndKeepsTheAllocation) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Instance instance = paper_instance(seed, 30);
    const TravelMatrices travel = euclidean(instance);
    Rng rng(seed);
    const SolveResult allocated = allocate_random(instance, travel, {}, rng);
    const SequencingResult s = sequence_with_cmaes(instance, travel, allocated.assignment, {}, rng);
    // Shorter routes cannot break range, and loads do not change: feasibility carries over (a shorter order
    // may even repair a range violation of Random's).
    if (allocated.cost.feasible) {
      EXPECT_TRUE(assignment_cost(instance, travel, s.assignment).feasible);
    }
    ASSERT_EQ(s.routes.size(), instance.vehicles().size());
    for (std::size_t v = 0; v < s.routes.size(); ++v) {
      const DistanceMatrix& m = travel.of(type_of(instance, v).kind);
      EXPECT_LE(route_length(m, s.assignment.routes[v]), route_length(m, allocated.assignment.routes[v]));
      EXPECT_EQ(s.routes[v].length_before, route_length(m, allocated.assignment.routes[v]));
      auto a = s.assignment.routes[v], b = allocated.assignment.routes[v];
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b);
    }
  }
}

TEST(Sequencing, AnOptimalRouteIsLeftAsItIs) {
  // Points on a circle through the base, visited in angular order: already optimal.
  DistanceMatrix m(6);
  std::vector<Point> p{{0, 0}, {1000, 1000}, {2000, 1500}, {3000, 1000}, {3000, 0}, {1500, -500}};
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j) m(i, j) = geometry::distance(p[i], p[j]);
  const std::vector<std::size_t> route{0, 1, 2, 3, 4};
  Rng rng(1);
  const RouteSequence s = sequence_route(m, route, {}, rng);
  EXPECT_EQ(s.tasks, route);
  EXPECT_EQ(s.length_after, s.length_before);
}

TEST(Sequencing, DeterministicForASeed) {
  const Instance instance = paper_instance(3, 30);
  const TravelMatrices travel = euclidean(instance);
  Rng a0(3);
  const SolveResult allocated = allocate_random(instance, travel, {}, a0);
  Rng r1(10), r2(10);
  const SequencingResult s1 = sequence_with_cmaes(instance, travel, allocated.assignment, {}, r1);
  const SequencingResult s2 = sequence_with_cmaes(instance, travel, allocated.assignment, {}, r2);
  EXPECT_EQ(s1.assignment.routes, s2.assignment.routes);
  EXPECT_EQ(s1.evaluations, s2.evaluations);
}

// A deadline already passed: every route keeps its input order (the best seen), the search says it was
// stopped, and the method record counts the routes; a deadline far ahead changes nothing.
TEST(Sequencing, ADeadlineStopsTheSearchKeepingTheBestOrderSoFar) {
  const Instance instance = paper_instance(3, 30);
  const TravelMatrices travel = euclidean(instance);
  Rng a0(3);
  const SolveResult allocated = allocate_random(instance, travel, {}, a0);
  SequencingOptions late;
  late.deadline = std::chrono::steady_clock::now();
  Rng r0(10);
  const SequencingResult stopped = sequence_with_cmaes(instance, travel, allocated.assignment, late, r0);
  EXPECT_EQ(stopped.assignment.routes, allocated.assignment.routes);
  EXPECT_EQ(stopped.evaluations, 0);
  std::size_t long_routes = 0;
  for (const auto& route : allocated.assignment.routes) long_routes += route.size() >= 2;
  ASSERT_GT(long_routes, 0u);
  EXPECT_EQ(stopped.routes_stopped_by_deadline, long_routes);
  Rng r1(10);
  const SolveResult recorded = sequence_solution(instance, travel, allocated, late, r1);
  EXPECT_EQ(std::get<std::int64_t>(*find_method(recorded.method, "cmaes.routes_stopped_by_time_limit")),
            static_cast<std::int64_t>(long_routes));

  SequencingOptions early;
  early.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  Rng r2(10), r3(10);
  const SequencingResult timed = sequence_with_cmaes(instance, travel, allocated.assignment, early, r2);
  const SequencingResult free = sequence_with_cmaes(instance, travel, allocated.assignment, {}, r3);
  EXPECT_EQ(timed.assignment.routes, free.assignment.routes);
  EXPECT_EQ(timed.evaluations, free.evaluations);
  EXPECT_EQ(timed.routes_stopped_by_deadline, 0u);
}

TEST(Sequencing, SolutionRecordsTheStepAndRecosts) {
  const Instance instance = paper_instance(2);
  const TravelMatrices travel = euclidean(instance);
  Rng rng(2);
  const SolveResult allocated = allocate_random(instance, travel, {}, rng);
  const SolveResult s = sequence_solution(instance, travel, allocated, {}, rng);
  EXPECT_EQ(s.status, PlanStatus::feasible);
  EXPECT_LE(s.cost.total_distance_m, allocated.cost.total_distance_m);
  EXPECT_EQ(std::get<std::string>(*find_method(s.method, "sequencing")), "cmaes");
  EXPECT_EQ(std::get<std::string>(*find_method(s.method, "allocation")), "random");
  EXPECT_NE(find_method(s.method, "cmaes.sigma0"), nullptr);
  SequencingOptions bad;
  bad.sigma0 = 0.0;
  EXPECT_NE(bad.invalid_reason(), "");
  EXPECT_THROW(sequence_with_cmaes(instance, travel, allocated.assignment, bad, rng), std::invalid_argument);
  EXPECT_THROW(sequence_with_cmaes(instance, travel, Assignment{}, {}, rng), std::invalid_argument);
}

}  // namespace
}  // namespace rescueplan::heuristics
