// The exact DP on the mission model (sorties, turnarounds, deadlines, priorities; all three objectives)
// against a brute force that enumerates every assignment, order and cut.

#include <gtest/gtest.h>

#include "brute_force.h"
#include "formulation/exact/exact_dp.h"

namespace rescueplan::exact {
namespace {

double value_of(const AssignmentCost& c, Objective o) { return objective_value(c, o); }
double value_of(const testing::MissionValue& v, Objective o) {
  return o == Objective::makespan ? v.makespan_s : o == Objective::distance ? v.distance_m : v.latency_s;
}
// The tie-break each objective names in formulation/objective.h.
double tie_of(const AssignmentCost& c, Objective o) { return o == Objective::makespan ? c.total_distance_m : c.makespan_s; }
double tie_of(const testing::MissionValue& v, Objective o) { return o == Objective::makespan ? v.distance_m : v.makespan_s; }

struct Tally {
  int feasible = 0, infeasible = 0, several_sorties = 0;
};

void expect_matches(const testing::Case& c, Tally& tally) {
  const testing::MissionOptima brute = testing::mission_brute_force(c.instance, c.travel);
  for (Objective o : {Objective::makespan, Objective::distance, Objective::latency}) {
    const std::string label = c.instance.name() + " " + to_string(o);
    const SolveResult dp = solve_exact_dp(c.instance, c.travel, {o});
    const auto& best = brute.of[static_cast<int>(o)];
    if (!best) {
      EXPECT_EQ(dp.status, PlanStatus::infeasible) << label;
      EXPECT_FALSE(dp.reason.empty()) << label;
      ++tally.infeasible;
      continue;
    }
    ++tally.feasible;
    ASSERT_EQ(dp.status, PlanStatus::optimal) << label << ": " << dp.reason;
    ASSERT_TRUE(dp.cost.feasible) << label << ": " << dp.cost.reason;
    EXPECT_EQ(dp.cost.late_tasks, 0) << label;
    const double value = value_of(*best, o), tie = tie_of(*best, o);
    EXPECT_NEAR(value_of(dp.cost, o), value, 1e-9 * std::max(1.0, value)) << label;
    EXPECT_NEAR(tie_of(dp.cost, o), tie, 1e-9 * std::max(1.0, tie)) << label;
    for (const auto& sizes : dp.assignment.sortie_sizes) tally.several_sorties += sizes.size() > 1;
  }
}

TEST(ExactDpMission, MatchesBruteForceWithPrioritiesDeadlinesAndSorties) {
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto c = testing::random_mission_case(seed, 4 + seed % 4, seed % 2 == 0);
    expect_matches(c, tally);
  }
  // Not vacuous: feasible and infeasible cases both occur, and optima that fly several sorties.
  EXPECT_GT(tally.feasible, 60);
  EXPECT_GT(tally.infeasible, 3);
  EXPECT_GT(tally.several_sorties, 10);
}

// Vehicles that are ready only later (the remaining problem of a replanned mission): the DP starts each
// vehicle's first sortie at its type's ready time, as schedule_sorties and so the brute force do.
TEST(ExactDpMission, MatchesBruteForceWithVehiclesReadyLater) {
  Tally tally;
  int late_starts = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto base = testing::random_mission_case(seed, 4 + seed % 3, seed % 2 == 0);
    Instance::Data d = base.instance.data();
    for (std::size_t k = 0; k < d.vehicle_types.size(); ++k) d.vehicle_types[k].ready_s = 150.0 * ((seed + k) % 3);
    const Instance instance(std::move(d));
    late_starts += instance.has_ready_times();
    expect_matches({instance, base.travel}, tally);
  }
  EXPECT_GT(late_starts, 20);
  EXPECT_GT(tally.feasible, 20);
  EXPECT_GT(tally.infeasible, 3);
}

// Without deadlines and with one sortie, latency still goes through the mission path: it must match too.
TEST(ExactDpMission, LatencyOnThePaperModelMatchesBruteForce) {
  Tally tally;
  for (std::uint64_t seed = 50; seed < 60; ++seed) {
    const auto c = testing::random_case(seed, 4 + seed % 4, seed % 2 == 1);
    expect_matches(c, tally);
  }
  EXPECT_GT(tally.feasible, 20);
}

// A deadline no sortie can meet makes the instance infeasible, and the reason names the task and deadline.
TEST(ExactDpMission, NamesTheTaskWhoseDeadlineNoVehicleMeets) {
  auto c = testing::random_case(3, 5, false);
  Instance::Data d = c.instance.data();
  d.tasks[1].deadline_s = 1.0;  // no vehicle crosses hundreds of metres in a second
  const Instance instance(std::move(d));
  const SolveResult r = solve_exact_dp(instance, c.travel, {Objective::latency});
  EXPECT_EQ(r.status, PlanStatus::infeasible);
  EXPECT_NE(r.reason.find("no vehicle can serve T2"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("deadline"), std::string::npos) << r.reason;
}

// One vehicle, two far tasks whose loads do not fit one sortie together: it needs two sorties and the
// turnaround between them; latency puts the high-priority task first.
TEST(ExactDpMission, ServesTwoSortiesInTheOrderLatencyPrefers) {
  Instance::Data d;
  d.name = "two-sorties";
  d.bounds = {{-1000.0, -1000.0}, {1000.0, 1000.0}};
  d.base = {0.0, 0.0};
  d.tasks.push_back({"minor", {600.0, 0.0}, 3.0, 0.0, 1.0});
  d.tasks.push_back({"critical", {-300.0, 0.0}, 3.0, 0.0, 9.0});
  d.vehicle_types.push_back({"uav", VehicleKind::air, 1, 10.0, 5000.0, 4.0, 1.0, 0.0, 2, 100.0});
  const Instance instance(std::move(d));
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  const SolveResult r = solve_exact_dp(instance, travel, {Objective::latency});
  ASSERT_EQ(r.status, PlanStatus::optimal) << r.reason;
  EXPECT_EQ(r.assignment.routes[0], (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(r.assignment.sortie_sizes[0], (std::vector<std::size_t>{1, 1}));
  // critical at 30 s; back at 60 s, turnaround to 160 s, minor at 220 s: 9 x 30 + 1 x 220.
  EXPECT_NEAR(r.cost.weighted_latency_s, 490.0, 1e-9);
  EXPECT_NEAR(r.cost.makespan_s, 280.0, 1e-9);
  // One sortie only: no plan carries 6 kg on a 4 kg payload.
  Instance::Data one = instance.data();
  one.vehicle_types[0].sorties = 1;
  EXPECT_EQ(solve_exact_dp(Instance(std::move(one)), travel, {Objective::latency}).status, PlanStatus::infeasible);
}

// The mission model's label stores grow as 2^n n: beyond 16 tasks it refuses, naming the limit, even when
// the paper model's limit (max_tasks, up to 20) would admit the instance.
TEST(ExactDpMission, RefusesMoreTasksThanItsLimitNamingIt) {
  const auto c = testing::random_mission_case(5, 17, false);
  ExactDpOptions options{Objective::latency};
  options.max_tasks = 20;
  try {
    solve_exact_dp(c.instance, c.travel, options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("limit of 16 of the mission model"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rescueplan::exact
