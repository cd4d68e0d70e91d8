#include "formulation/exact/lower_bounds.h"

#include <gtest/gtest.h>

#include "brute_force.h"
#include "formulation/benchmark_io.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/walk_bound.h"
#include "formulation/load_instance.h"
#include "formulation/scenario_generator.h"

namespace rescueplan::exact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const LowerBound& named(const LowerBoundReport& r, const std::string& prefix) {
  for (const LowerBound& b : r.bounds)
    if (b.name.rfind(prefix, 0) == 0) return b;
  throw std::runtime_error("no bound named " + prefix);
}

TEST(LowerBounds, NeverExceedTheOptimum) {
  int lifted_makespan = 0, lifted_distance = 0;
  int compared = 0;
  for (std::uint64_t seed = 300; seed < 330; ++seed) {
    const auto c = testing::random_case(seed, 4 + seed % 5, seed % 3 == 0);
    for (Objective o : {Objective::makespan, Objective::distance}) {
      const SolveResult dp = solve_exact_dp(c.instance, c.travel, {o});
      const LowerBoundReport report = lower_bounds(c.instance, c.travel, {o});
      ASSERT_FALSE(report.bounds.empty());
      if (dp.status != PlanStatus::optimal) continue;
      ++compared;
      const double optimum = o == Objective::makespan ? dp.cost.makespan_s : dp.cost.total_distance_m;
      for (const LowerBound& b : report.bounds)
        EXPECT_LE(b.value, optimum) << c.instance.name() << " " << to_string(o) << " " << b.name;
      EXPECT_GE(report.best.value, report.bounds.front().value);
      // The set-partitioning LP bound (last) is a real number, and at least as strong as the cheap ones here.
      EXPECT_TRUE(std::isfinite(report.bounds.back().value)) << c.instance.name() << " " << to_string(o);
      EXPECT_GE(report.bounds.back().value, report.bounds.front().value - 1e-6 * optimum) << c.instance.name();
      // The size-free bounds dominate the cheap ones they extend.
      if (o == Objective::makespan) {
        const double rt = named(report, "round-trip").value, dv = named(report, "distinct-vehicles").value;
        EXPECT_GE(dv, rt) << c.instance.name();
        lifted_makespan += dv > rt * (1 + 1e-9);
      } else {
        const double ce = named(report, "cheapest-entry").value, as = named(report, "assignment").value;
        EXPECT_GE(as, ce - 1e-9 * optimum) << c.instance.name();
        lifted_distance += as > ce * (1 + 1e-9);
      }
      // Knowing the optimum must not lift the bound past it either.
      LowerBoundOptions told{o};
      told.upper_bound = optimum;
      EXPECT_LE(lower_bounds(c.instance, c.travel, told).best.value, optimum) << c.instance.name();
    }
  }
  EXPECT_GT(compared, 20);
  EXPECT_GT(lifted_makespan, 0);  // the tests above are not vacuous
  EXPECT_GT(lifted_distance, 0);
}

// Beyond the enumeration limit the size-free bounds are the strongest: finite, and above the cheap ones.
TEST(LowerBounds, PaperThirtyAndSixtyGetTheSizeFreeBounds) {
  for (const char* file : {"paper-30.json", "paper-60.json"}) {
    const Instance instance = load_instance(std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/" + file);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    const LowerBoundReport m = lower_bounds(instance, travel, {Objective::makespan});
    EXPECT_TRUE(std::isfinite(named(m, "distinct-vehicles").value)) << file;
    EXPECT_GE(named(m, "distinct-vehicles").value, named(m, "round-trip").value) << file;
    const LowerBoundReport d = lower_bounds(instance, travel, {Objective::distance});
    EXPECT_TRUE(std::isfinite(named(d, "assignment").value)) << file;
    EXPECT_GT(named(d, "assignment").value, named(d, "cheapest-entry").value) << file;
    EXPECT_TRUE(std::isfinite(named(d, "walk relaxation").value)) << file;
    EXPECT_GT(d.best.value, named(d, "cheapest-entry").value) << file;
  }
}

TEST(LowerBounds, SetPartitioningBoundIsOnlyForEnumerableSizes) {
  const auto c = testing::random_case(9, 6, false);
  LowerBoundOptions options{Objective::distance};
  options.max_enumerated_tasks = 5;
  EXPECT_EQ(lower_bounds(c.instance, c.travel, options).bounds.size(), 3u);  // cheapest-entry, assignment, walk
  options.max_enumerated_tasks = 6;
  EXPECT_EQ(lower_bounds(c.instance, c.travel, options).bounds.size(), 4u);
}

// The paper-sized instances (12-15 tasks, obstacles, geodesic matrices) where the set-partitioning LP once
// fell back to the cheap bound: it must be finite, at most the DP optimum and above the cheap bounds.
TEST(LowerBounds, SetPartitioningBoundOnTwelveToFifteenTasks) {
  std::vector<Instance> instances{load_instance(std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/paper-15.json")};
  for (const auto& [tasks, uavs, ugvs, seed] : {std::tuple{12, 10, 5, 1}, std::tuple{13, 3, 2, 4}, std::tuple{15, 3, 2, 2},
                                                std::tuple{14, 10, 5, 7}}) {
    GeneratorOptions g;
    g.tasks = tasks;
    g.uavs = uavs;
    g.ugvs = ugvs;
    g.seed = static_cast<std::uint64_t>(seed);
    instances.push_back(generate_scenario(g));
  }
  for (const Instance& instance : instances) {
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    for (Objective o : {Objective::makespan, Objective::distance}) {
      const SolveResult dp = solve_exact_dp(instance, travel, {o});
      ASSERT_EQ(dp.status, PlanStatus::optimal) << instance.name();
      const double optimum = o == Objective::makespan ? dp.cost.makespan_s : dp.cost.total_distance_m;
      const LowerBoundReport report = lower_bounds(instance, travel, {o});
      for (const LowerBound& b : report.bounds)
        EXPECT_LE(b.value, optimum) << instance.name() << " " << to_string(o) << " " << b.name;
      const LowerBound& lp = named(report, "set-partitioning");
      EXPECT_TRUE(std::isfinite(lp.value)) << instance.name() << " " << to_string(o);
      EXPECT_GE(lp.value, report.bounds.front().value - 1e-9 * optimum) << instance.name() << " " << to_string(o);
      if (o == Objective::distance) {
        EXPECT_GT(lp.value, 0.9 * optimum) << instance.name();
      }
    }
  }
}

// Ranges of 2.5-9 km on a 2 km square make the walk relaxation's length resource bind; rounding of arc
// lengths into units must never cut a feasible route. 120 scenarios against the DP optimum.
TEST(LowerBounds, WalkRelaxationNeverExceedsTheOptimumUnderTightRanges) {
  int compared = 0;
  double ratio_sum = 0.0;
  for (std::uint64_t seed = 500; seed < 620; ++seed) {
    const auto c = testing::random_case(seed, 5 + seed % 5, seed % 2 == 0);
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {Objective::distance});
    if (dp.status != PlanStatus::optimal) continue;
    LowerBoundOptions options{Objective::distance};
    options.max_enumerated_tasks = 0;
    const double walk = named(lower_bounds(c.instance, c.travel, options), "walk relaxation").value;
    EXPECT_LE(walk, dp.cost.total_distance_m) << c.instance.name();
    ratio_sum += walk / dp.cost.total_distance_m;
    ++compared;
  }
  ASSERT_GT(compared, 80);
  EXPECT_GT(ratio_sum / compared, 0.8);  // not vacuous
}

// The walk relaxation needs no enumeration, so it can be checked against published optima beyond the DP's
// reach: CVRPLIB with the file's fleet, rounded distances, unlimited range.
TEST(LowerBounds, WalkRelaxationStaysBelowPublishedCvrpOptima) {
  for (const auto& [file, vehicles, optimum] : {std::tuple{"E-n13-k4", 4, 247.0}, std::tuple{"P-n16-k8", 8, 450.0},
                                                 std::tuple{"A-n32-k5", 5, 784.0}, std::tuple{"E-n30-k3", 3, 534.0},
                                                 std::tuple{"P-n22-k8", 8, 603.0}}) {
    const Instance instance = read_benchmark(std::string(RESCUEPLAN_TEST_DATA_DIR) + "/benchmarks/cvrp/" + file + ".vrp",
                                             {vehicles, EuclideanRule::rounded});
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    LowerBoundOptions options{Objective::distance};
    options.max_enumerated_tasks = 0;  // the size-free bounds only
    const LowerBoundReport report = lower_bounds(instance, travel, options);
    const double walk = named(report, "walk relaxation").value;
    EXPECT_LE(walk, optimum) << file;
    EXPECT_GT(walk, 0.8 * optimum) << file;  // and not vacuous
    // Told the optimum (step sizes only), it must still stay below it.
    options.upper_bound = optimum;
    EXPECT_LE(named(lower_bounds(instance, travel, options), "walk relaxation").value, optimum) << file;
  }
}

}  // namespace
}  // namespace rescueplan::exact

namespace rescueplan::exact {
namespace {

// Every bound of every objective against the DP's proven optimum on mission scenarios: priorities,
// deadlines, 1-3 sorties and turnarounds (tests/exact/brute_force.h).
TEST(LowerBounds, NeverExceedTheMissionOptimum) {
  int compared = 0, positional_lifts = 0, sortie_workload_lifts = 0;
  for (std::uint64_t seed = 700; seed < 820; ++seed) {
    const auto c = testing::random_mission_case(seed, 4 + seed % 4, seed % 2 == 0);
    for (Objective o : {Objective::makespan, Objective::distance, Objective::latency}) {
      const SolveResult dp = solve_exact_dp(c.instance, c.travel, {o});
      LowerBoundOptions options{o};
      options.max_enumerated_tasks = seed % 6 == 0 ? 16 : 0;  // the set-partitioning LP on a sixth of them
      const LowerBoundReport report = lower_bounds(c.instance, c.travel, options);
      ASSERT_FALSE(report.bounds.empty());
      if (dp.status != PlanStatus::optimal) continue;
      ++compared;
      const double optimum = objective_value(dp.cost, o);
      for (const LowerBound& b : report.bounds)
        EXPECT_LE(b.value, optimum) << c.instance.name() << " " << to_string(o) << " " << b.name;
      if (o == Objective::latency) {
        const double early = named(report, "earliest arrival").value, pos = named(report, "positional").value;
        EXPECT_GE(pos, early * (1 - 1e-9)) << c.instance.name();
        positional_lifts += pos > early * (1 + 1e-9);
      } else if (o == Objective::makespan) {
        sortie_workload_lifts += named(report, "sortie workload").value > named(report, "workload").value * (1 + 1e-9);
      }
    }
  }
  EXPECT_GT(compared, 150);
  EXPECT_GT(positional_lifts, 10);  // not vacuous
  EXPECT_GT(sortie_workload_lifts, 10);
}

// One vehicle, two tasks too heavy to share a sortie: the optimum flies two. Bounds derived for one sortie
// per vehicle said otherwise (assignment: one base copy per vehicle, so the two tasks had to be joined;
// distinct-vehicles: two tasks that cannot share a route on one vehicle, +infinity; set-partitioning: one
// route per vehicle, infeasible; walk: one walk per vehicle).
TEST(LowerBounds, StayValidWhenAVehicleFliesSeveralSorties) {
  Instance::Data d;
  d.name = "two-sorties";
  d.bounds = {{-1000.0, -1000.0}, {1000.0, 1000.0}};
  d.base = {0.0, 0.0};
  d.tasks.push_back({"minor", {600.0, 0.0}, 3.0, 0.0, 1.0});
  d.tasks.push_back({"critical", {-300.0, 0.0}, 3.0, 0.0, 9.0});
  d.vehicle_types.push_back({"uav", VehicleKind::air, 1, 10.0, 5000.0, 4.0, 1.0, 0.0, 2, 100.0});
  const Instance instance(std::move(d));
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  for (Objective o : {Objective::makespan, Objective::distance, Objective::latency}) {
    const SolveResult dp = solve_exact_dp(instance, travel, {o});
    ASSERT_EQ(dp.status, PlanStatus::optimal) << dp.reason;
    const double optimum = objective_value(dp.cost, o);
    const LowerBoundReport report = lower_bounds(instance, travel, {o});
    for (const LowerBound& b : report.bounds) {
      EXPECT_LE(b.value, optimum) << to_string(o) << " " << b.name;
      EXPECT_TRUE(std::isfinite(b.value)) << to_string(o) << " " << b.name;
    }
  }
  // The sortie workload sees both sorties: entries of 30 and 60 s, two legs home of at least 30 s and the
  // 100 s turnaround, 250 s (the optimum flies 280 s).
  EXPECT_NEAR(named(lower_bounds(instance, travel, {Objective::makespan}), "sortie workload").value, 250.0, 1e-6);
}

// The walk relaxation stops at its deadline with the best value so far, valid as every value of the ascent
// is: never above the value without a deadline, and none (-infinity) when the deadline has already passed.
TEST(LowerBounds, WalkRelaxationStopsAtItsDeadlineWithAValidValue) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto c = testing::random_case(seed, 9, false);
    std::vector<detail::WalkType> types;
    for (const VehicleType& t : c.instance.vehicle_types())
      types.push_back({t.kind == VehicleKind::air ? &c.travel.air : &c.travel.ground, t.payload_kg, t.range_m,
                       t.count * t.sorties});
    const double full = detail::walk_lagrangian_bound(types, c.instance.tasks(), 0.0, kInf);
    const double none = detail::walk_lagrangian_bound(types, c.instance.tasks(), 0.0, kInf,
                                                      std::chrono::steady_clock::now());
    EXPECT_EQ(none, -kInf) << seed;
    const double soon = detail::walk_lagrangian_bound(types, c.instance.tasks(), 0.0, kInf,
                                                      std::chrono::steady_clock::now() + std::chrono::milliseconds(1));
    EXPECT_LE(soon, full) << seed;
  }
}

}  // namespace
}  // namespace rescueplan::exact
