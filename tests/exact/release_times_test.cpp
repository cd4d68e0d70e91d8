// Release times (tasks[].release: an early vehicle waits, the arrival is the release) in the exact methods:
// the exact DP against the mission brute force for every objective, branch-and-price and the compact MILP
// against the DP, and the column-generation latency bound below the optimum. Each test counts optima where
// a release binds (an arrival equals it), so that a method ignoring releases would fail it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "brute_force.h"
#include "core/random.h"
#include "formulation/exact/branch_and_price.h"
#include "formulation/exact/column_generation.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/labelling_pricer.h"
#include "formulation/exact/milp.h"
#include "formulation/exact/ng_growth.h"
#include "formulation/exact/pricing_slots.h"
#include "formulation/sortie_schedule.h"

namespace rescueplan::exact {
namespace {

// Releases on about half the tasks (so that they bind in some routes and not in others): from 0.5 to 4
// times the fastest direct arrival, or up to 0.8 times the task's deadline where it has one (a release after
// the deadline the instance refuses, one just before it leaves few ways to serve the task).
Instance with_releases(const testing::Case& c, std::uint64_t seed, double latest = 4.0) {
  Rng rng(seed * 104729 + 5);
  Instance::Data d = c.instance.data();
  d.name += "-released";
  double fastest = 0.0;
  for (const VehicleType& t : d.vehicle_types) fastest = std::max(fastest, t.speed_mps);
  for (std::size_t k = 0; k < d.tasks.size(); ++k) {
    if (!rng.bernoulli(0.5)) continue;
    Task& t = d.tasks[k];
    t.release_s = t.has_deadline() ? rng.uniform(0.0, 0.8) * t.deadline_s
                                   : rng.uniform(0.5, latest) * c.travel.air(0, k + 1) / fastest;
  }
  return Instance(std::move(d));
}

// Whether some task of the plan is reached exactly at its release (it waited, or arrived just then).
bool a_release_binds(const Instance& instance, const TravelMatrices& travel, const Assignment& a) {
  for (std::size_t v = 0; v < a.routes.size(); ++v) {
    if (a.routes[v].empty()) continue;
    const VehicleType& type = instance.vehicle_types()[instance.vehicles()[v].type];
    const SortieSchedule s = schedule_sorties(instance, type, travel.of(type.kind), a.routes[v], a.sorties_of(v));
    for (std::size_t i = 0; i < s.arrivals_s.size(); ++i) {
      const Task& task = instance.tasks()[a.routes[v][i]];
      if (task.has_release() && s.arrivals_s[i] == task.release_s) return true;
    }
  }
  return false;
}

double value_of(const testing::MissionValue& v, Objective o) {
  return o == Objective::makespan ? v.makespan_s : o == Objective::distance ? v.distance_m : v.latency_s;
}
double tie_of(const AssignmentCost& c, Objective o) { return o == Objective::makespan ? c.total_distance_m : c.makespan_s; }
double tie_of(const testing::MissionValue& v, Objective o) { return o == Objective::makespan ? v.distance_m : v.makespan_s; }

struct Tally {
  int feasible = 0, infeasible = 0, binds = 0, several_sorties = 0, changed = 0;
};

// The DP's optimum of every objective equals the brute force's (value and tie-break), its plan is feasible
// by the evaluator and the value it reports is the evaluator's.
void expect_dp_matches_brute_force(const testing::Case& c, Tally& tally) {
  const testing::MissionOptima brute = testing::mission_brute_force(c.instance, c.travel, 1e-12);
  for (Objective o : {Objective::makespan, Objective::distance, Objective::latency}) {
    const std::string label = c.instance.name() + " " + to_string(o);
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {o});
    const auto& best = brute.of[static_cast<int>(o)];
    if (!best) {
      EXPECT_EQ(dp.status, PlanStatus::infeasible) << label;
      ++tally.infeasible;
      continue;
    }
    ++tally.feasible;
    ASSERT_EQ(dp.status, PlanStatus::optimal) << label << ": " << dp.reason;
    ASSERT_TRUE(dp.cost.feasible) << label << ": " << dp.cost.reason;
    const double value = value_of(*best, o), tie = tie_of(*best, o);
    EXPECT_NEAR(objective_value(dp.cost, o), value, 1e-9 * std::max(1.0, value)) << label;
    EXPECT_NEAR(tie_of(dp.cost, o), tie, 1e-9 * std::max(1.0, tie)) << label;
    tally.binds += a_release_binds(c.instance, c.travel, dp.assignment);
    for (const auto& sizes : dp.assignment.sortie_sizes) tally.several_sorties += sizes.size() > 1;
  }
}

// 3-7 tasks, 1-2 types with 1-3 sorties, turnarounds, priorities, deadlines on about half the tasks, releases
// on about half; every third seed with vehicles ready later.
TEST(ReleaseTimes, ExactDpMatchesBruteForceForEveryObjective) {
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 48; ++seed) {
    testing::Case c = testing::random_mission_case(seed, 3 + seed % 5, seed % 2 == 0);
    Instance::Data d = c.instance.data();
    // The deadlines are drawn for the UAV from time 0: the UGV alone, or vehicles ready later, get them
    // moved by as much, or few of these would be feasible.
    if (seed % 4 == 1) {
      d.vehicle_types.erase(d.vehicle_types.begin());  // the UGV alone (it carries every task)
      for (Task& t : d.tasks)
        if (t.has_deadline()) t.deadline_s *= 2.0;
    }
    if (seed % 3 == 0) {
      for (std::size_t k = 0; k < d.vehicle_types.size(); ++k) d.vehicle_types[k].ready_s = 120.0 * ((seed + k) % 3);
      for (Task& t : d.tasks)
        if (t.has_deadline()) t.deadline_s += 240.0;
    }
    c.instance = Instance(std::move(d));
    c.instance = with_releases(c, seed);
    expect_dp_matches_brute_force(c, tally);
  }
  EXPECT_GT(tally.feasible, 70);  // of 144 (81 when written)
  EXPECT_GT(tally.infeasible, 20);
  EXPECT_GT(tally.binds, 35);  // optima that wait for a release (48)
  EXPECT_GT(tally.several_sorties, 15);
}

// Late releases on the tasks without a deadline and looser deadlines on the others: a wait then often makes
// a later task late whatever the start, so that sortie labels die (a dead label must not dominate a live one).
TEST(ReleaseTimes, ExactDpMatchesBruteForceWhenWaitsMakeLaterTasksLate) {
  Tally tally;
  for (std::uint64_t seed = 100; seed < 140; ++seed) {
    testing::Case c = testing::random_mission_case(seed, 4 + seed % 4, seed % 2 == 0);
    Instance::Data d = c.instance.data();
    for (Task& t : d.tasks)
      if (t.has_deadline()) t.deadline_s *= 1.5;
    c.instance = Instance(std::move(d));
    c.instance = with_releases(c, seed, 8.0);
    expect_dp_matches_brute_force(c, tally);
  }
  EXPECT_GT(tally.feasible, 60);  // of 120 (78 when written)
  EXPECT_GT(tally.binds, 30);     // (42)
}

// Latency without deadlines, one sortie each: the case where the sortie labels' latency test decides most.
TEST(ReleaseTimes, ExactDpLatencyWithoutDeadlinesMatchesBruteForce) {
  Tally tally;
  for (std::uint64_t seed = 60; seed < 80; ++seed) {
    testing::Case c = testing::random_case(seed, 4 + seed % 4, seed % 2 == 1);
    Instance::Data d = c.instance.data();
    Rng rng(seed);
    for (Task& t : d.tasks) t.priority = std::array{9.0, 3.0, 1.0}[rng.below(3)];
    if (seed % 2 == 0)
      for (VehicleType& t : d.vehicle_types) t.sorties = 2;
    c.instance = Instance(std::move(d));
    c.instance = with_releases(c, seed);
    expect_dp_matches_brute_force(c, tally);
  }
  EXPECT_GT(tally.feasible, 50);  // of 60 (57 when written)
  EXPECT_GT(tally.binds, 25);     // (37)
}

// A task released late is served when it is released, not before: a vehicle that would be there at 40 s
// waits to 100 s, and the plan's latency and makespan count from there.
TEST(ReleaseTimes, ExactDpWaitsForALateRelease) {
  Instance::Data d;
  d.name = "late-release";
  d.bounds = {{-1000.0, -1000.0}, {1000.0, 1000.0}};
  d.base = {0.0, 0.0};
  d.tasks.push_back({"A", {400.0, 0.0}, 1.0, 0.0, 1.0});
  d.tasks.push_back({"B", {-200.0, 0.0}, 1.0, 10.0, 9.0});
  d.tasks[0].release_s = 100.0;
  d.vehicle_types.push_back({"uav", VehicleKind::air, 1, 10.0, 5000.0, 4.0, 1.0, 0.0});
  const Instance instance(std::move(d));
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  const SolveResult r = solve_exact_dp(instance, travel, {Objective::latency});
  ASSERT_EQ(r.status, PlanStatus::optimal) << r.reason;
  // B first: at 20 s, served to 30 s; A reached at 90 s, waits to 100 s; home at 140 s.
  EXPECT_EQ(r.assignment.routes[0], (std::vector<std::size_t>{1, 0}));
  EXPECT_NEAR(r.cost.weighted_latency_s, 9.0 * 20.0 + 100.0, 1e-9);
  EXPECT_NEAR(r.cost.makespan_s, 140.0, 1e-9);
  const SolveResult m = solve_exact_dp(instance, travel, {Objective::makespan});
  EXPECT_NEAR(m.cost.makespan_s, 140.0, 1e-9);
}

// Three tasks on a line from the base, X at 100 m, Y at 200 m, Z at 300 m, one UAV at 10 m/s, one sortie;
// X released at 100 s, Z at 300 s. The sortie X, Y, Z is shorter, earlier in its offsets and as early at Z
// as Y, X, Z (both wait for Z to 300 s), but waits at X with Y still to serve.
Instance three_on_a_line(double priority_y, double deadline_x, double deadline_y) {
  Instance::Data d;
  d.name = "three-on-a-line";
  d.bounds = {{-1000.0, -1000.0}, {1000.0, 1000.0}};
  d.base = {0.0, 0.0};
  d.tasks.push_back({"X", {100.0, 0.0}, 1.0, 0.0, 1.0});
  d.tasks.push_back({"Y", {200.0, 0.0}, 1.0, 0.0, priority_y});
  d.tasks.push_back({"Z", {300.0, 0.0}, 1.0, 0.0, 1.0});
  d.tasks[0].release_s = 100.0;
  d.tasks[0].deadline_s = deadline_x;
  d.tasks[1].deadline_s = deadline_y;
  d.tasks[2].release_s = 300.0;
  d.vehicle_types.push_back({"uav", VehicleKind::air, 1, 10.0, 5000.0, 4.0, 1.0, 0.0});
  return Instance(std::move(d));
}

// Latency: X, Y, Z costs 100 + 9 x 110 + 300 = 1390, Y, X, Z 9 x 20 + 100 + 300 = 580 (the optimum). The
// labels' offsets alone (sum p_i c_i: 220 against 260) would let X, Y, Z dominate; the latency at the
// earliest start does not.
TEST(ReleaseTimes, ExactDpLatencyDominanceCountsTheWaits) {
  const Instance instance = three_on_a_line(9.0, no_deadline, no_deadline);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  const SolveResult r = solve_exact_dp(instance, travel, {Objective::latency});
  ASSERT_EQ(r.status, PlanStatus::optimal) << r.reason;
  EXPECT_EQ(r.assignment.routes[0], (std::vector<std::size_t>{1, 0, 2}));
  EXPECT_NEAR(r.cost.weighted_latency_s, 580.0, 1e-9);
}

// Y due at 50 s, X at 150 s: X, Y, Z reaches Y at 110 s whatever the start (its wait at X), so that sortie is
// dead, and must not dominate Y, X, Z (the only order that serves all three: Z is released too late to come
// before X or Y), though it is shorter and no later.
TEST(ReleaseTimes, ExactDpDeadSortieDominatesNothing) {
  const Instance instance = three_on_a_line(1.0, 150.0, 50.0);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  for (Objective o : {Objective::makespan, Objective::distance, Objective::latency}) {
    const SolveResult r = solve_exact_dp(instance, travel, {o});
    ASSERT_EQ(r.status, PlanStatus::optimal) << to_string(o) << ": " << r.reason;
    EXPECT_EQ(r.assignment.routes[0], (std::vector<std::size_t>{1, 0, 2})) << to_string(o);
    EXPECT_NEAR(r.cost.total_distance_m, 800.0, 1e-9) << to_string(o);
    EXPECT_NEAR(r.cost.makespan_s, 330.0, 1e-9) << to_string(o);
  }
}

// Branch-and-price minimises distance with deadlines and releases (one sortie, vehicles ready at 0): where a
// release and a deadline together rule routes out, it must find the DP's optimum, and that optimum must
// differ from the one without releases often enough for the comparison to mean something.
TEST(ReleaseTimes, BranchAndPriceProvesTheDpOptimumWithDeadlinesAndReleases) {
  Tally tally;
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    testing::Case c = testing::random_mission_case(seed, 3 + seed % 6, seed % 2 == 0);
    Instance::Data d = c.instance.data();
    for (VehicleType& t : d.vehicle_types) t.sorties = 1;
    // Looser deadlines, later releases on the tasks without one: a wait there delays the tasks after it.
    for (Task& t : d.tasks)
      if (t.has_deadline()) t.deadline_s *= 1.5;
    c.instance = Instance(std::move(d));
    const SolveResult without = solve_exact_dp(c.instance, c.travel, {Objective::distance});
    c.instance = with_releases(c, seed, 8.0);
    ASSERT_TRUE(branch_and_price_unsupported(c.instance, Objective::distance).empty()) << c.instance.name();
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {Objective::distance});
    BranchAndPriceOptions o;
    o.time_limit_s = dp.status == PlanStatus::optimal ? 60.0 : 0.5;
    const BranchAndPriceResult bnp = solve_branch_and_price(c.instance, c.travel, o);
    if (dp.status != PlanStatus::optimal) {
      EXPECT_NE(bnp.solve.status, PlanStatus::optimal) << c.instance.name() << ": " << bnp.summary();
      ++tally.infeasible;
      tally.changed += without.status == PlanStatus::optimal;
      continue;
    }
    ++compared;
    const double optimum = dp.cost.total_distance_m;
    ASSERT_EQ(bnp.solve.status, PlanStatus::optimal) << c.instance.name() << ": " << bnp.summary();
    EXPECT_NEAR(bnp.solve.cost.total_distance_m, optimum, 1e-6 * optimum) << c.instance.name() << ": " << bnp.summary();
    EXPECT_TRUE(bnp.solve.cost.feasible) << c.instance.name() << ": " << bnp.solve.cost.reason;
    EXPECT_LE(bnp.root_bound, optimum * (1 + 1e-9)) << c.instance.name();
    tally.binds += a_release_binds(c.instance, c.travel, dp.assignment);
    tally.changed += without.status == PlanStatus::optimal && without.cost.total_distance_m < optimum * (1 - 1e-9);
  }
  EXPECT_GT(compared, 70);        // of 150 (97 when written)
  EXPECT_GT(tally.binds, 35);     // (59)
  EXPECT_GT(tally.changed, 8);  // releases made the optimum dearer, or the instance infeasible (13)
}

// The compact MILP (one sortie, no deadlines) with releases, and on every other seed types ready at
// different times: its makespan and distance optima equal the DP's.
TEST(ReleaseTimes, MilpAgreesWithTheDp) {
  int compared = 0, binds = 0, later = 0;
  for (std::uint64_t seed = 300; seed < 316; ++seed) {
    testing::Case c = testing::random_case(seed, 4 + seed % 3, seed % 2 == 1);
    Instance::Data d = c.instance.data();
    if (seed % 2 == 0) d.vehicle_types[0].ready_s = 150.0;
    c.instance = Instance(std::move(d));
    const SolveResult without = solve_exact_dp(c.instance, c.travel, {Objective::makespan});
    c.instance = with_releases(c, seed, 8.0);
    for (Objective o : {Objective::makespan, Objective::distance}) {
      const std::string label = c.instance.name() + " " + to_string(o);
      ASSERT_TRUE(milp_unsupported(c.instance, o).empty()) << label << ": " << milp_unsupported(c.instance, o);
      const SolveResult dp = solve_exact_dp(c.instance, c.travel, {o});
      MilpOptions options;
      options.objective = o;
      options.max_nodes = 0;  // no node budget: proven optimal
      const MilpResult milp = solve_milp(c.instance, c.travel, options);
      if (dp.status != PlanStatus::optimal) {
        EXPECT_EQ(milp.solve.status, PlanStatus::infeasible) << label;
        continue;
      }
      ++compared;
      ASSERT_EQ(milp.solve.status, PlanStatus::optimal) << label << ": " << milp.solve.reason;
      ASSERT_TRUE(milp.solve.cost.feasible) << label << ": " << milp.solve.cost.reason;
      const double value = objective_value(dp.cost, o);
      EXPECT_NEAR(objective_value(milp.solve.cost, o), value, 1e-6 * value) << label;
      EXPECT_NEAR(tie_of(milp.solve.cost, o), tie_of(dp.cost, o), 1e-5 * tie_of(dp.cost, o)) << label;
      EXPECT_LE(milp.best_bound, value * (1 + 1e-9)) << label;
      binds += a_release_binds(c.instance, c.travel, dp.assignment);
      if (o == Objective::makespan)
        later += without.status == PlanStatus::optimal && without.cost.makespan_s < value * (1 - 1e-9);
    }
  }
  EXPECT_GT(compared, 16);  // of 32 (22 when written)
  EXPECT_GT(binds, 8);      // (13)
  EXPECT_GT(later, 3);      // releases made the least makespan later (6)
}

// The column-generation latency bound prices whole schedules with the waits: a valid bound (below the
// optimum), and above the bound of the same instance without releases where releases bind.
TEST(ReleaseTimes, ColumnGenerationLatencyBoundStaysBelowTheOptimum) {
  int compared = 0, raised = 0;
  for (std::uint64_t seed = 1; seed <= 48; ++seed) {
    testing::Case c = testing::random_mission_case(seed, 4 + seed % 4, seed % 2 == 0);
    ColumnGenerationOptions options;
    options.heuristic_pricing = false;
    const ColumnGenerationResult plain = column_generation_latency_bound(c.instance, c.travel, options);
    c.instance = with_releases(c, seed);
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {Objective::latency});
    if (dp.status != PlanStatus::optimal) continue;
    const ColumnGenerationResult cg = column_generation_latency_bound(c.instance, c.travel, options);
    ++compared;
    const double optimum = dp.cost.weighted_latency_s;
    EXPECT_LE(cg.bound, optimum * (1 + 1e-9)) << c.instance.name();
    if (cg.converged && plain.converged) {
      EXPECT_GE(cg.bound, plain.bound * (1 - 1e-9)) << c.instance.name();
      raised += cg.bound > plain.bound * (1 + 1e-6);
    }
  }
  EXPECT_GT(compared, 15);  // of 48 (25 when written)
  EXPECT_GT(raised, 10);    // (19)
}

// The pricer's two ways to time a route (its labels, route_cost_if_feasible) against schedule_sorties, on
// every elementary one-sortie route of small scenarios with deadlines and releases: the same feasibility
// (deadlines after the waits) and, under the latency cost, the same cost, also for the columns the labelling
// returns. Column generation and branch-and-price rest on both.
TEST(ReleaseTimes, PricerTimesRoutesAsTheScheduleDoes) {
  int routes = 0, late_only_by_waiting = 0, columns = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    testing::Case c = testing::random_mission_case(seed, 3 + seed % 4, seed % 2 == 0);
    Instance::Data d = c.instance.data();
    for (VehicleType& t : d.vehicle_types) {
      t.sorties = 1;
      t.ready_s = seed % 3 == 0 ? 60.0 : 0.0;
    }
    c.instance = Instance(std::move(d));
    const Instance plain = c.instance;
    c.instance = with_releases(c, seed, 8.0);
    std::vector<detail::TypeSlot> slots = detail::type_slots(c.instance, c.travel, 8, false);
    for (detail::TypeSlot& slot : slots) {
      const VehicleType& type = c.instance.vehicle_types()[slot.type];
      detail::PricingProblem& p = slot.problem;
      p.latency_cost = true;
      p.start_s = type.ready_s;
      const DistanceMatrix& m = c.travel.of(type.kind);
      std::vector<std::size_t> route;
      std::vector<bool> used(c.instance.num_tasks(), false);
      const std::function<void()> grow = [&] {
        for (std::size_t t : p.eligible) {
          if (used[t]) continue;
          route.push_back(t);
          used[t] = true;
          const SortieSchedule s = schedule_sorties(c.instance, type, m, route, {});
          const double cost = detail::route_cost_if_feasible(p, route);
          if (keeps_limits(type, s) && std::isfinite(s.distance_m)) {
            ++routes;
            EXPECT_NEAR(cost, s.weighted_latency_s, 1e-9 * std::max(1.0, s.weighted_latency_s)) << c.instance.name();
          } else if (s.late_tasks > 0 && keeps_limits(type, schedule_sorties(plain, type, m, route, {}))) {
            ++late_only_by_waiting;
            EXPECT_LT(cost, 0.0) << c.instance.name();
          }
          grow();
          used[t] = false;
          route.pop_back();
        }
      };
      grow();
      // Duals high enough that every route prices negative: the columns returned carry their true latency.
      const std::vector<double> duals(c.instance.num_tasks(), 1e7);
      detail::PricingLimits limits;
      limits.max_columns = 100000;
      const detail::PricingResult r = detail::price_routes(p, slot.neighbourhoods, duals, limits);
      for (const detail::RouteColumn& column : r.columns) {
        if (!detail::elementary(column.tasks)) continue;
        const SortieSchedule s = schedule_sorties(c.instance, type, m, column.tasks, {});
        EXPECT_EQ(s.late_tasks, 0) << c.instance.name();
        EXPECT_NEAR(column.cost, s.weighted_latency_s, 1e-9 * std::max(1.0, s.weighted_latency_s)) << c.instance.name();
        ++columns;
      }
    }
  }
  EXPECT_GT(routes, 2000);               // (4153 when written)
  EXPECT_GT(late_only_by_waiting, 25);   // routes a deadline rules out only because of a wait (46)
  EXPECT_GT(columns, 1500);              // (3274)
}

// A release later than every travel time in the scenario (beyond the MILP's former big-M time bound): the
// vehicle waits an hour, and the MILP's optimum is still the DP's.
TEST(ReleaseTimes, MilpWaitsForAReleaseBeyondEveryTravelTime) {
  for (std::uint64_t seed : {401, 402}) {
    testing::Case c = testing::random_case(seed, 4, false);
    Instance::Data d = c.instance.data();
    d.tasks[1].release_s = 3600.0;
    c.instance = Instance(std::move(d));
    for (Objective o : {Objective::makespan, Objective::distance}) {
      const SolveResult dp = solve_exact_dp(c.instance, c.travel, {o});
      ASSERT_EQ(dp.status, PlanStatus::optimal) << dp.reason;
      EXPECT_GT(dp.cost.makespan_s, 3600.0);
      MilpOptions options;
      options.objective = o;
      options.max_nodes = 0;
      const MilpResult milp = solve_milp(c.instance, c.travel, options);
      ASSERT_EQ(milp.solve.status, PlanStatus::optimal) << c.instance.name() << ": " << milp.solve.reason;
      EXPECT_NEAR(objective_value(milp.solve.cost, o), objective_value(dp.cost, o), 1e-6 * objective_value(dp.cost, o))
          << c.instance.name() << " " << to_string(o);
      EXPECT_NEAR(milp.solve.cost.makespan_s, dp.cost.makespan_s, 1e-5 * dp.cost.makespan_s) << c.instance.name();
    }
  }
}

}  // namespace
}  // namespace rescueplan::exact
