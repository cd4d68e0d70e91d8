#include "formulation/exact/branch_and_price.h"

#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <tuple>

#include "brute_force.h"
#include "formulation/benchmark_io.h"
#include "formulation/exact/capacity_cuts.h"
#include "formulation/exact/column_generation.h"
#include "formulation/exact/exact_dp.h"

namespace rescueplan::exact {
namespace {

Instance cvrp(const std::string& file, int vehicles) {
  return read_benchmark(std::string(RESCUEPLAN_TEST_DATA_DIR) + "/benchmarks/cvrp/" + file + ".vrp",
                        {vehicles, EuclideanRule::rounded});
}

// 200 random scenarios of 3-14 tasks (plain, perturbed ground matrices with unreachable pairs, and the mission
// model where the master times it exactly): branch-and-price proves the DP's optimum, its plan is what the
// evaluator measures, its bounds stay below it, and enough of them branch and cut for that to mean something.
// Each is solved with the defaults (both cuts, route enumeration) and with capacity cuts alone: the
// subset-row cuts close most of these at the root, so the second run is what makes the branching meet the
// DP, with route enumeration on every other seed (where the tree has found a plan, it closes nodes over
// their listed routes and must find any cheaper plan there).
TEST(BranchAndPrice, ProvesTheDpOptimumOnRandomScenarios) {
  int compared = 0, branched = 0, cut = 0, subset_rows = 0, below_root = 0, proven_infeasible = 0, enumerated = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const std::size_t tasks = 3 + seed % 12;
    const auto c = seed % 4 == 3 ? testing::random_mission_case(seed, tasks, seed % 2 == 0)
                                 : testing::random_case(seed, tasks, seed % 4 == 1);
    if (!branch_and_price_unsupported(c.instance, Objective::distance).empty()) continue;
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {Objective::distance});
    for (const bool with_subset_rows : {true, false}) {
    BranchAndPriceOptions o;
    o.subset_row_cuts = with_subset_rows;
    o.route_enumeration = with_subset_rows || seed % 2 == 0;
    // Infeasibility is proven only where the LP needs the artificial columns by half or more; otherwise
    // the search runs to its limit, so it gets a short one.
    o.time_limit_s = dp.status == PlanStatus::optimal ? 120.0 : 0.5;
    const BranchAndPriceResult bnp = solve_branch_and_price(c.instance, c.travel, o);
    if (dp.status != PlanStatus::optimal) {
      EXPECT_EQ(dp.status, PlanStatus::infeasible) << c.instance.name();
      EXPECT_NE(bnp.solve.status, PlanStatus::optimal) << c.instance.name() << ": " << bnp.summary();
      proven_infeasible += bnp.solve.status == PlanStatus::infeasible;
      continue;
    }
    compared += with_subset_rows;
    const double optimum = dp.cost.total_distance_m;
    ASSERT_EQ(bnp.solve.status, PlanStatus::optimal) << c.instance.name() << ": " << bnp.summary();
    EXPECT_NEAR(bnp.solve.cost.total_distance_m, optimum, 1e-6 * optimum) << c.instance.name() << ": " << bnp.summary();
    const AssignmentCost measured = assignment_cost(c.instance, c.travel, bnp.solve.assignment);
    EXPECT_TRUE(measured.feasible) << c.instance.name() << ": " << measured.reason;
    EXPECT_DOUBLE_EQ(measured.total_distance_m, bnp.solve.cost.total_distance_m) << c.instance.name();
    EXPECT_LE(bnp.root_bound, optimum * (1 + 1e-9)) << c.instance.name();
    EXPECT_LE(bnp.root_bound_without_cuts, bnp.root_bound * (1 + 1e-9)) << c.instance.name();
    enumerated += bnp.enumerated_nodes > 0;
    if (!o.route_enumeration) {
      EXPECT_EQ(bnp.enumerations, 0u);
    }
    if (with_subset_rows) {
      subset_rows += bnp.subset_row_cuts > 0;
    } else {
      EXPECT_EQ(bnp.subset_row_cuts, 0u);
      branched += bnp.nodes > 1;
      cut += bnp.cuts > 0;
      below_root += bnp.root_bound < optimum * (1 - 1e-6);
    }
    }
  }
  EXPECT_GT(compared, 90);
  EXPECT_GT(proven_infeasible, 10);  // counted in both runs
  EXPECT_GT(branched, 5);
  EXPECT_GT(cut, 10);
  EXPECT_GT(subset_rows, 5);
  EXPECT_GT(below_root, 5);
  EXPECT_GT(enumerated, 5);
}

// Neighbourhoods of two let nearly every route cycle; growing them (ng_max_size) must lift the root LP (its
// ng-routes are a subset of the smaller neighbourhoods'), never above the optimum, and the search must still
// prove the DP's optimum. Without cuts the root bound is the LP over the grown neighbourhoods.
TEST(BranchAndPrice, GrownNeighbourhoodsLiftTheRootAndKeepTheOptimum) {
  int compared = 0, grew = 0, lifted = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const std::size_t tasks = 6 + seed % 5;
    const auto c = testing::random_case(seed, tasks, seed % 2 == 1);
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {Objective::distance});
    if (dp.status != PlanStatus::optimal) continue;
    const double optimum = dp.cost.total_distance_m;
    BranchAndPriceOptions o;
    o.ng_size = 2;
    o.capacity_cuts = false;
    o.subset_row_cuts = false;
    o.route_enumeration = false;
    o.time_limit_s = 120.0;
    o.ng_max_size = 2;
    const BranchAndPriceResult fixed = solve_branch_and_price(c.instance, c.travel, o);
    o.ng_max_size = 16;
    const BranchAndPriceResult grown = solve_branch_and_price(c.instance, c.travel, o);
    ASSERT_EQ(fixed.solve.status, PlanStatus::optimal) << c.instance.name() << ": " << fixed.summary();
    ASSERT_EQ(grown.solve.status, PlanStatus::optimal) << c.instance.name() << ": " << grown.summary();
    EXPECT_NEAR(grown.solve.cost.total_distance_m, optimum, 1e-6 * optimum) << c.instance.name();
    EXPECT_EQ(fixed.ng_growths, 0u);
    EXPECT_LE(grown.root_bound, optimum * (1 + 1e-9)) << c.instance.name() << ": " << grown.summary();
    EXPECT_GE(grown.root_bound, fixed.root_bound - 1e-6 * optimum) << c.instance.name() << ": " << grown.summary();
    ++compared;
    grew += grown.ng_growths > 0;
    lifted += grown.root_bound > fixed.root_bound + 1e-6 * optimum;
  }
  EXPECT_GT(compared, 50);
  EXPECT_GT(grew, 20);
  EXPECT_GT(lifted, 10);
}

// Published CVRPLIB optima (the file's fleet, rounded distances): proven, the plan's length is the optimum.
TEST(BranchAndPrice, ProvesPublishedCvrpOptima) {
  for (const auto& [file, vehicles, optimum] : {std::tuple{"E-n13-k4", 4, 247.0}, std::tuple{"P-n16-k8", 8, 450.0},
                                                 std::tuple{"E-n22-k4", 4, 375.0}, std::tuple{"P-n22-k8", 8, 603.0}}) {
    const Instance instance = cvrp(file, vehicles);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    const BranchAndPriceResult r = solve_branch_and_price(instance, travel, {});
    EXPECT_EQ(r.solve.status, PlanStatus::optimal) << file << ": " << r.summary();
    EXPECT_DOUBLE_EQ(r.solve.cost.total_distance_m, optimum) << file << ": " << r.summary();
    EXPECT_DOUBLE_EQ(r.bound, optimum) << file;
    EXPECT_TRUE(r.integral_costs) << file;
    EXPECT_TRUE(assignment_cost(instance, travel, r.solve.assignment).feasible) << file;
  }
}

// Cut short by a node or a time limit, the search says so and returns a bound no higher than the optimum and
// no lower than the root's; whatever plan it has is feasible and no cheaper than the optimum.
TEST(BranchAndPrice, LimitsReturnAValidBound) {
  const Instance instance = cvrp("P-n16-k8", 8);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  BranchAndPriceOptions o;
  o.max_nodes = 1;
  o.primal_heuristic_nodes = 0;
  o.subset_row_cuts = false;  // with them the root closes this one
  const BranchAndPriceResult one = solve_branch_and_price(instance, travel, o);
  EXPECT_EQ(one.solve.status, PlanStatus::timeout) << one.summary();
  EXPECT_LE(one.bound, 450.0);
  EXPECT_GE(one.bound, std::ceil(one.root_bound - 1e-6) - 1e-9) << one.summary();
  EXPECT_NE(one.solve.reason.find("lower bound"), std::string::npos) << one.solve.reason;

  const Instance larger = cvrp("A-n37-k6", 6);
  const TravelMatrices larger_travel = travel_matrices(larger, DistanceModel::geodesic);
  o = {};
  o.time_limit_s = 0.3;
  const BranchAndPriceResult cut = solve_branch_and_price(larger, larger_travel, o);
  EXPECT_NE(cut.solve.status, PlanStatus::infeasible) << cut.summary();
  EXPECT_LE(cut.bound, 949.0) << cut.summary();
  if (!cut.solve.assignment.routes.empty() && cut.solve.cost.feasible) {
    EXPECT_GE(cut.solve.cost.total_distance_m, 949.0);
  }
}

// Without cuts the tree is larger but proves the same optimum; the root bound without cuts is the
// column-generation bound, which the cuts only raise, capacity cuts first and subset-row cuts beyond them.
TEST(BranchAndPrice, CutsChangeTheTreeNotTheOptimum) {
  const Instance instance = cvrp("P-n16-k8", 8);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  BranchAndPriceOptions no_cuts;
  no_cuts.capacity_cuts = false;
  no_cuts.subset_row_cuts = false;
  BranchAndPriceOptions capacity_only;
  capacity_only.subset_row_cuts = false;
  const BranchAndPriceResult capacity = solve_branch_and_price(instance, travel, capacity_only);
  const BranchAndPriceResult plain = solve_branch_and_price(instance, travel, no_cuts);
  const BranchAndPriceResult with = solve_branch_and_price(instance, travel, {});
  EXPECT_EQ(plain.solve.status, PlanStatus::optimal) << plain.summary();
  EXPECT_DOUBLE_EQ(plain.solve.cost.total_distance_m, with.solve.cost.total_distance_m);
  EXPECT_EQ(plain.cuts, 0u);
  const ColumnGenerationResult cg = column_generation_distance_bound(instance, travel, {});
  EXPECT_NEAR(plain.root_bound, cg.bound, 1e-6 * cg.bound) << plain.summary() << " / " << cg.summary();
  EXPECT_GE(capacity.root_bound, plain.root_bound - 1e-6) << capacity.summary();
  EXPECT_GE(with.root_bound, capacity.root_bound - 1e-6) << with.summary();
  EXPECT_DOUBLE_EQ(capacity.solve.cost.total_distance_m, with.solve.cost.total_distance_m);
  EXPECT_GT(with.subset_row_cuts, 0u) << with.summary();
  EXPECT_EQ(capacity.subset_row_cuts, 0u);
}

// A start plan is the first incumbent: a search stopped after the root returns it (no longer), with the
// same bound as without it; an infeasible start is ignored.
TEST(BranchAndPrice, StartPlanIsTheFirstIncumbent) {
  const Instance instance = cvrp("P-n16-k8", 8);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  const BranchAndPriceResult optimum = solve_branch_and_price(instance, travel, {});
  ASSERT_EQ(optimum.solve.status, PlanStatus::optimal) << optimum.summary();
  BranchAndPriceOptions o;
  o.max_nodes = 1;
  o.primal_heuristic_nodes = 0;
  o.capacity_cuts = o.subset_row_cuts = false;  // a root that does not close
  o.route_enumeration = false;                   // nor by its routes, once the start is the incumbent
  const BranchAndPriceResult alone = solve_branch_and_price(instance, travel, o);
  ASSERT_EQ(alone.solve.status, PlanStatus::timeout) << alone.summary();
  EXPECT_FALSE(alone.solve.cost.feasible && alone.solve.cost.total_distance_m <= 450.0) << alone.summary();
  const BranchAndPriceResult started = solve_branch_and_price(instance, travel, o, &optimum.solve.assignment);
  EXPECT_EQ(started.solve.status, PlanStatus::timeout) << started.summary();
  EXPECT_TRUE(started.solve.cost.feasible);
  EXPECT_DOUBLE_EQ(started.solve.cost.total_distance_m, 450.0) << started.summary();
  EXPECT_DOUBLE_EQ(started.root_bound, alone.root_bound);
  Assignment broken = optimum.solve.assignment;
  broken.routes[0].clear();  // its tasks are then served by nobody
  broken.sortie_sizes.clear();
  const BranchAndPriceResult ignored = solve_branch_and_price(instance, travel, o, &broken);
  EXPECT_EQ(ignored.solve.assignment.routes, alone.solve.assignment.routes);
}

// From the optimal plan as the start, the root's gap is small enough to list every route a cheaper plan could
// use, and CBC over them proves the start optimal at the root: no branching, with or without the cuts.
// Without the enumeration the same search needs a tree.
TEST(BranchAndPrice, RouteEnumerationProvesTheStartOptimalAtTheRoot) {
  const Instance instance = cvrp("P-n16-k8", 8);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  const BranchAndPriceResult optimum = solve_branch_and_price(instance, travel, {});
  ASSERT_EQ(optimum.solve.status, PlanStatus::optimal) << optimum.summary();
  BranchAndPriceOptions o;
  o.capacity_cuts = o.subset_row_cuts = false;
  o.primal_heuristic_nodes = 0;
  const BranchAndPriceResult listed = solve_branch_and_price(instance, travel, o, &optimum.solve.assignment);
  EXPECT_EQ(listed.solve.status, PlanStatus::optimal) << listed.summary();
  EXPECT_EQ(listed.nodes, 1u) << listed.summary();
  EXPECT_EQ(listed.enumerated_nodes, 1u) << listed.summary();
  EXPECT_GT(listed.enumerated_routes, 0u) << listed.summary();
  EXPECT_DOUBLE_EQ(listed.solve.cost.total_distance_m, 450.0) << listed.summary();
  EXPECT_DOUBLE_EQ(listed.bound, 450.0) << listed.summary();
  o.route_enumeration = false;
  const BranchAndPriceResult branched = solve_branch_and_price(instance, travel, o, &optimum.solve.assignment);
  EXPECT_EQ(branched.solve.status, PlanStatus::optimal) << branched.summary();
  EXPECT_GT(branched.nodes, 1u) << branched.summary();
  EXPECT_EQ(branched.enumerations, 0u);
}

// Started from the makespan optimum, a worse plan by distance, the root lists its routes within the gap and
// CBC over them must find the distance optimum there: on random scenarios the result is the DP's, and in
// enough of them it was found that way (the root closed by enumeration with a plan better than the start).
TEST(BranchAndPrice, RouteEnumerationFindsTheCheaperPlanFromAWorseStart) {
  int improved_by_enumeration = 0, compared = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const auto c = testing::random_case(seed, 5 + seed % 8, seed % 3 == 1);
    const SolveResult distance = solve_exact_dp(c.instance, c.travel, {Objective::distance});
    if (distance.status != PlanStatus::optimal) continue;
    const SolveResult makespan = solve_exact_dp(c.instance, c.travel, {Objective::makespan});
    ASSERT_EQ(makespan.status, PlanStatus::optimal) << c.instance.name();
    BranchAndPriceOptions o;
    o.subset_row_cuts = false;
    o.primal_heuristic_nodes = 0;
    const BranchAndPriceResult r = solve_branch_and_price(c.instance, c.travel, o, &makespan.assignment);
    ASSERT_EQ(r.solve.status, PlanStatus::optimal) << c.instance.name() << ": " << r.summary();
    const double optimum = distance.cost.total_distance_m;
    EXPECT_NEAR(r.solve.cost.total_distance_m, optimum, 1e-6 * optimum) << c.instance.name() << ": " << r.summary();
    EXPECT_TRUE(assignment_cost(c.instance, c.travel, r.solve.assignment).feasible) << c.instance.name();
    ++compared;
    improved_by_enumeration += r.nodes == 1 && r.enumerated_nodes == 1 &&
                               makespan.cost.total_distance_m > optimum * (1 + 1e-6);
  }
  EXPECT_GT(compared, 45);
  EXPECT_GT(improved_by_enumeration, 30);
}

TEST(BranchAndPrice, IsDeterministic) {
  const Instance instance = cvrp("P-n16-k8", 8);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
  BranchAndPriceOptions o;
  const BranchAndPriceResult a = solve_branch_and_price(instance, travel, o);
  const BranchAndPriceResult b = solve_branch_and_price(instance, travel, o);
  EXPECT_EQ(a.solve.status, PlanStatus::optimal) << a.summary();
  EXPECT_EQ(a.solve.assignment.routes, b.solve.assignment.routes);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.cuts, b.cuts);
}

// A matrix without the triangle inequality: the base is 10 from A but 1 from B and C, each 1 from A. With
// a range of 4 the only route through A is base-B-A-C-base (4); the pricer once dropped it at A, whose
// direct way back (10) broke the range, and called the instance infeasible. The bounds and the proof must
// hold on such matrices (ground matrices of the tests are perturbed that way).
TEST(BranchAndPrice, ReturnsThroughOtherTasksWhereTheDirectLegIsLonger) {
  Instance::Data d;
  d.name = "non-metric";
  d.bounds = {{-10.0, -10.0}, {10.0, 10.0}};
  d.base = {0.0, 0.0};
  for (int k = 0; k < 3; ++k) d.tasks.push_back({fmt::format("T{}", k + 1), {1.0 + k, 1.0}, 1.0, 0.0});
  d.vehicle_types.push_back({"ugv", VehicleKind::ground, 1, 1.0, 4.0, 10.0, 1.0, 0.0});
  const Instance instance(std::move(d));
  DistanceMatrix m(4);
  const auto set = [&](std::size_t i, std::size_t j, double v) { m(i, j) = m(j, i) = v; };
  set(0, 1, 10.0);  // base - A
  set(0, 2, 1.0);   // base - B
  set(0, 3, 1.0);   // base - C
  set(1, 2, 1.0);
  set(1, 3, 1.0);
  set(2, 3, 5.0);
  const TravelMatrices travel{m, m};
  const SolveResult dp = solve_exact_dp(instance, travel, {Objective::distance});
  ASSERT_EQ(dp.status, PlanStatus::optimal) << dp.reason;
  EXPECT_DOUBLE_EQ(dp.cost.total_distance_m, 4.0);
  const BranchAndPriceResult bnp = solve_branch_and_price(instance, travel, {});
  EXPECT_EQ(bnp.solve.status, PlanStatus::optimal) << bnp.summary();
  EXPECT_DOUBLE_EQ(bnp.solve.cost.total_distance_m, 4.0) << bnp.summary();
  const ColumnGenerationResult cg = column_generation_distance_bound(instance, travel, {});
  EXPECT_LE(cg.bound, 4.0 + 1e-9) << cg.summary();
}

// The capacity cuts divide by the largest payload of the fleet. With an unlimited type listed before a
// 10 kg one, that largest payload was once taken as 10 kg, and the separation added cuts such as "enter the
// 18 kg cluster twice", which the optimum (the unlimited vehicle's one trip round the three 6 kg tasks)
// breaks: invalid cuts, whose bounds prove nothing. No cut is valid with an unlimited payload.
TEST(BranchAndPrice, CapacityCutsUseTheLargestPayloadEvenWhenUnlimited) {
  Instance::Data d;
  d.name = "unlimited-first";
  d.bounds = {{-2000.0, -2000.0}, {2000.0, 2000.0}};
  d.base = {0.0, 0.0};
  d.tasks.push_back({"T1", {1000.0, 0.0}, 6.0, 0.0});
  d.tasks.push_back({"T2", {1010.0, 0.0}, 6.0, 0.0});
  d.tasks.push_back({"T3", {1000.0, 10.0}, 6.0, 0.0});
  d.vehicle_types.push_back({"truck", VehicleKind::ground, 1, 1.0, 1e6, std::numeric_limits<double>::infinity(), 1.0, 0.0});
  d.vehicle_types.push_back({"drone", VehicleKind::air, 1, 1.0, 1e6, 10.0, 1.0, 0.0});
  const Instance instance(std::move(d));
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  const SolveResult dp = solve_exact_dp(instance, travel, {Objective::distance});
  ASSERT_EQ(dp.status, PlanStatus::optimal) << dp.reason;
  const BranchAndPriceResult bnp = solve_branch_and_price(instance, travel, {});
  EXPECT_EQ(bnp.cuts, 0u) << bnp.summary();
  EXPECT_LE(bnp.root_bound, dp.cost.total_distance_m * (1 + 1e-9)) << bnp.summary();
  EXPECT_EQ(bnp.solve.status, PlanStatus::optimal) << bnp.summary();
  EXPECT_NEAR(bnp.solve.cost.total_distance_m, dp.cost.total_distance_m, 1e-6 * dp.cost.total_distance_m) << bnp.summary();
}

TEST(BranchAndPrice, RefusesWhatItCannotProve) {
  const auto c = testing::random_case(3, 5, false);
  EXPECT_NE(branch_and_price_unsupported(c.instance, Objective::makespan).find("total distance"), std::string::npos);
  EXPECT_TRUE(branch_and_price_unsupported(c.instance, Objective::distance).empty());
  BranchAndPriceOptions o;
  o.ng_size = 0;
  EXPECT_THROW(solve_branch_and_price(c.instance, c.travel, o), std::invalid_argument);
  o = {};
  o.time_limit_s = 0.0;
  EXPECT_NE(o.invalid_reason().find("time limit"), std::string::npos);
}

// Two tasks of 6 kg with a 10 kg payload cannot share a route: a solution entering their set once breaks
// ceil(12 / 10) = 2, and the separation finds that set; a solution entering it twice is left alone.
TEST(CapacityCuts, SeparatesARoundedCapacityViolation) {
  const std::size_t size = 4;  // base + 3 tasks
  std::vector<double> flow(size * size, 0.0);
  const auto arc = [&](std::size_t i, std::size_t j, double v) { flow[i * size + j] += v; };
  arc(0, 1, 1.0);  // 0 -> 1 -> 2 -> 0 and 0 -> 3 -> 0
  arc(1, 2, 1.0);
  arc(2, 0, 1.0);
  arc(0, 3, 1.0);
  arc(3, 0, 1.0);
  const std::vector<double> demand{6.0, 6.0, 1.0};
  const std::vector<detail::CapacityCut> cuts = detail::separate_capacity_cuts(flow, demand, 10.0, 10);
  ASSERT_FALSE(cuts.empty());
  EXPECT_EQ(cuts[0].in_set, (std::vector<bool>{true, true, false}));
  EXPECT_DOUBLE_EQ(cuts[0].rhs, 2.0);
  EXPECT_NEAR(cuts[0].violation, 1.0, 1e-12);
  EXPECT_EQ(detail::entries_into(cuts[0], {0, 1}), 1);
  EXPECT_EQ(detail::entries_into(cuts[0], {0, 2, 1}), 2);
  EXPECT_EQ(detail::entries_into(cuts[0], {2}), 0);

  std::vector<double> split(size * size, 0.0);
  flow.swap(split);
  arc(0, 1, 1.0);
  arc(1, 0, 1.0);
  arc(0, 2, 1.0);
  arc(2, 3, 1.0);
  arc(3, 0, 1.0);
  EXPECT_TRUE(detail::separate_capacity_cuts(flow, demand, 10.0, 10).empty());
}

}  // namespace
}  // namespace rescueplan::exact
