// The timing rule and the best cut into sorties (formulation/sortie_schedule.h), against hand-computed
// times and against every cut enumerated.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/random.h"
#include "formulation/sortie_schedule.h"
#include "formulation/travel_matrices.h"

namespace rescueplan {
namespace {

Instance::Data line_data() {
  Instance::Data d;
  d.name = "line";
  d.bounds = {{-1000, -1000}, {1000, 1000}};
  d.base = {0, 0};
  VehicleType uav;
  uav.name = "uav";
  uav.count = 1;
  uav.speed_mps = 10.0;
  uav.range_m = 450.0;
  uav.payload_kg = 10.0;
  uav.sorties = 3;
  uav.turnaround_s = 30.0;
  d.vehicle_types = {uav};
  d.tasks = {{"A", {100, 0}, 4.0, 5.0}, {"B", {200, 0}, 4.0, 5.0}, {"C", {-100, 0}, 4.0, 5.0}};
  return d;
}

TEST(SortieSchedule, FollowsTheTimingRule) {
  Instance::Data d = line_data();
  d.tasks[0].priority = 9.0;
  d.tasks[2].deadline_s = 60.0;
  const Instance instance(d);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  const std::vector<std::size_t> tasks{0, 1, 2};
  const std::vector<std::size_t> sizes{2, 1};
  const SortieSchedule s = schedule_sorties(instance, instance.vehicle_types()[0], travel.air, tasks, sizes);
  // A at 10 s, serve 5 s; B at 25 s, serve 5 s; back at 50 s; turnaround to 80 s; C at 90 s; back at 105 s.
  ASSERT_EQ(s.arrivals_s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.arrivals_s[0], 10.0);
  EXPECT_DOUBLE_EQ(s.arrivals_s[1], 25.0);
  EXPECT_DOUBLE_EQ(s.arrivals_s[2], 90.0);
  EXPECT_DOUBLE_EQ(s.duration_s, 105.0);
  EXPECT_DOUBLE_EQ(s.distance_m, 600.0);
  EXPECT_DOUBLE_EQ(s.max_sortie_distance_m, 400.0);
  EXPECT_DOUBLE_EQ(s.max_sortie_load_kg, 8.0);
  EXPECT_DOUBLE_EQ(s.weighted_latency_s, 9.0 * 10.0 + 25.0 + 90.0);
  EXPECT_EQ(s.late_tasks, 1);  // C, due at 60 s
  EXPECT_TRUE(schedule_violation(instance, instance.vehicle_types()[0], s).has_value());
}

// A vehicle ready only at 100 s (replanning's remaining problem) does everything 100 s later; a deadline it
// could meet from 0 it now misses.
TEST(SortieSchedule, StartsAtTheTypesReadyTime) {
  Instance::Data d = line_data();
  d.tasks[2].deadline_s = 150.0;
  d.vehicle_types[0].ready_s = 100.0;
  const Instance instance(d);
  EXPECT_TRUE(instance.has_ready_times());
  EXPECT_TRUE(instance.has_mission_timing());
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  const std::vector<std::size_t> tasks{0, 1, 2};
  const std::vector<std::size_t> sizes{2, 1};
  const SortieSchedule s = schedule_sorties(instance, instance.vehicle_types()[0], travel.air, tasks, sizes);
  ASSERT_EQ(s.arrivals_s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.arrivals_s[0], 110.0);
  EXPECT_DOUBLE_EQ(s.arrivals_s[1], 125.0);
  EXPECT_DOUBLE_EQ(s.arrivals_s[2], 190.0);
  EXPECT_DOUBLE_EQ(s.duration_s, 205.0);
  EXPECT_EQ(s.late_tasks, 1);
  const auto cut = best_sortie_cut(instance, instance.vehicle_types()[0], travel.air, tasks, Objective::latency);
  ASSERT_TRUE(cut.has_value() == false || cut->arrivals_s.front() >= 100.0);
}

TEST(SortieSchedule, RefusesANegativeReadyTime) {
  Instance::Data d = line_data();
  d.vehicle_types[0].ready_s = -1.0;
  EXPECT_THROW(Instance{d}, InvalidInstance);
}

TEST(SortieSchedule, PayloadForcesASecondSortieAndTheCutFindsIt) {
  Instance::Data d = line_data();
  d.tasks[0].demand_kg = d.tasks[1].demand_kg = 6.0;  // A and B cannot share a sortie
  const Instance instance(d);
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  const std::vector<std::size_t> tasks{0, 1, 2};
  const auto cut = best_sortie_cut(instance, instance.vehicle_types()[0], travel.air, tasks, Objective::makespan);
  ASSERT_TRUE(cut.has_value());
  // A | B C would fly 600 m in its second sortie, beyond the 450 m range: A | B | C is the only cut.
  EXPECT_EQ(cut->sortie_sizes, (std::vector<std::size_t>{1, 1, 1}));
  d.vehicle_types[0].sorties = 1;
  const Instance one(d);
  EXPECT_FALSE(best_sortie_cut(one, one.vehicle_types()[0], travel.air, tasks, Objective::makespan).has_value());
}

// Every cut of `tasks` into at most `sorties` non-empty consecutive parts, by bit pattern of cut points.
std::optional<SortieSchedule> best_by_enumeration(const Instance& instance, const DistanceMatrix& m,
                                                  const std::vector<std::size_t>& tasks, Objective objective) {
  const VehicleType& type = instance.vehicle_types()[0];
  std::optional<SortieSchedule> best;
  const std::size_t n = tasks.size();
  for (unsigned cuts = 0; cuts < (1u << (n - 1)); ++cuts) {
    std::vector<std::size_t> sizes{1};
    for (std::size_t i = 1; i < n; ++i) {
      if (cuts & (1u << (i - 1))) sizes.push_back(0);
      ++sizes.back();
    }
    const SortieSchedule s = schedule_sorties(instance, type, m, tasks, sizes);
    if (schedule_violation(instance, type, s)) continue;
    const auto key = [&](const SortieSchedule& x) {
      switch (objective) {
        case Objective::makespan: return std::pair{x.duration_s, x.distance_m};
        case Objective::distance: return std::pair{x.distance_m, x.duration_s};
        case Objective::latency: return std::pair{x.weighted_latency_s, x.duration_s};
      }
      return std::pair{0.0, 0.0};
    };
    if (!best || key(s) < key(*best)) best = s;
  }
  return best;
}

// Random routes on the line scenario's type, each best cut against every cut enumerated; `releases`: some
// tasks released after 0, so that an early vehicle waits.
void expect_best_cut_is_best_of_every_cut(bool releases) {
  Rng rng(releases ? 11 : 7);
  int waits = 0;
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Instance::Data d = line_data();
    d.tasks.clear();
    const std::size_t n = 2 + rng.below(6);
    for (std::size_t k = 0; k < n; ++k) {
      std::string id = "T";
      id += std::to_string(k);
      Task t{id, {rng.uniform(-300, 300), rng.uniform(-300, 300)}, rng.uniform(0, 6),
             rng.uniform(0, 20)};
      t.priority = rng.bernoulli(0.3) ? 9.0 : 1.0;
      if (rng.bernoulli(0.4)) t.deadline_s = rng.uniform(40, 400);
      if (releases && rng.bernoulli(0.5)) t.release_s = std::min(rng.uniform(0, 250), t.deadline_s);
      d.tasks.push_back(t);
    }
    d.vehicle_types[0].sorties = 1 + rng.below(4);
    d.vehicle_types[0].range_m = rng.uniform(700, 2000);
    d.vehicle_types[0].turnaround_s = rng.uniform(0, 60);
    const Instance instance(d);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
    std::vector<std::size_t> tasks(n);
    for (std::size_t k = 0; k < n; ++k) tasks[k] = k;
    rng.shuffle(tasks);
    for (Objective objective : {Objective::makespan, Objective::distance, Objective::latency}) {
      const auto expected = best_by_enumeration(instance, travel.air, tasks, objective);
      const auto got = best_sortie_cut(instance, instance.vehicle_types()[0], travel.air, tasks, objective);
      ASSERT_EQ(got.has_value(), expected.has_value()) << "trial " << trial << " " << to_string(objective);
      if (!got) {
        ++infeasible;
        continue;
      }
      ++feasible;
      EXPECT_NEAR(route_objective(*got, objective), route_objective(*expected, objective), 1e-9)
          << "trial " << trial << " " << to_string(objective);
      for (std::size_t i = 0; i < got->arrivals_s.size(); ++i) {
        const Task& task = instance.tasks()[tasks[i]];
        EXPECT_GE(got->arrivals_s[i], task.release_s) << "trial " << trial;
        waits += got->arrivals_s[i] == task.release_s && task.has_release();
      }
    }
  }
  // The random draws must exercise both outcomes, or the comparison proves little.
  EXPECT_GT(feasible, 100);
  EXPECT_GT(infeasible, 30);
  if (releases) {
    EXPECT_GT(waits, 50);  // arrivals held back to a release
  }
}

TEST(SortieSchedule, BestCutEqualsTheBestOfEveryCut) { expect_best_cut_is_best_of_every_cut(false); }

TEST(SortieSchedule, BestCutEqualsTheBestOfEveryCutWithReleaseTimes) { expect_best_cut_is_best_of_every_cut(true); }

// A vehicle early for a release waits there: the arrival (service start) is the release, and everything
// after it moves on from there.
TEST(SortieSchedule, AnEarlyVehicleWaitsForTheRelease) {
  Instance::Data d = line_data();
  d.tasks[1].release_s = 40.0;  // B: reached at 25 s without it
  d.tasks[2].deadline_s = 100.0;
  const Instance instance(d);
  EXPECT_TRUE(instance.has_release_times());
  EXPECT_TRUE(instance.has_mission_timing());
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  const std::vector<std::size_t> tasks{0, 1, 2};
  const std::vector<std::size_t> sizes{2, 1};
  const SortieSchedule s = schedule_sorties(instance, instance.vehicle_types()[0], travel.air, tasks, sizes);
  // A at 10 s; B reached at 25 s, served from 40 s to 45 s; back at 65 s; turnaround to 95 s; C at 105 s.
  ASSERT_EQ(s.arrivals_s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.arrivals_s[0], 10.0);
  EXPECT_DOUBLE_EQ(s.arrivals_s[1], 40.0);
  EXPECT_DOUBLE_EQ(s.arrivals_s[2], 105.0);
  EXPECT_DOUBLE_EQ(s.duration_s, 120.0);
  EXPECT_EQ(s.late_tasks, 1);  // C, due at 100 s: the wait made it late
  // No cut of this order keeps C's deadline (one sortie is beyond the range); served first, C is in time.
  EXPECT_FALSE(best_sortie_cut(instance, instance.vehicle_types()[0], travel.air, tasks, Objective::makespan));
  const std::vector<std::size_t> c_first{2, 0, 1};
  const auto cut = best_sortie_cut(instance, instance.vehicle_types()[0], travel.air, c_first, Objective::makespan);
  ASSERT_TRUE(cut.has_value());
  EXPECT_EQ(cut->late_tasks, 0);
  EXPECT_GE(cut->arrivals_s[2], 40.0);
}

}  // namespace
}  // namespace rescueplan
