// The mission simulator: its executed plan passes validate --events, keeps every step's flown part, and its
// baselines count what they must.

#include <gtest/gtest.h>

#include <map>

#include "formulation/evaluate.h"
#include "formulation/route_clock.h"
#include "replanning/simulate.h"
#include "replanning_fixture.h"
#include "validation/event_rules.h"

namespace rescueplan::replanning {
namespace {

using testing::events;
using testing::mission15;
using testing::quick_options;

const char* const stream = R"([
  {"time": 200, "type": "new_task", "task": {"id": "N1", "position": [1500, 2500], "demand": 1, "priority": 9, "deadline": 3000}},
  {"time": 300, "type": "cancel_task", "task": "T7"},
  {"time": 450, "type": "speed_factor", "vehicle": "ugv-1", "factor": 0.6},
  {"time": 600, "type": "obstacle", "obstacle": {"center": [-2000, 2000], "radius": 400, "blocks": "all"}},
  {"time": 900, "type": "vehicle_lost", "vehicle": "uav-2"},
  {"time": 900, "type": "new_task", "task": {"id": "N2", "position": [-4000, -1000], "demand": 1, "service_time": 120}}
])";

TEST(Simulate, ItsExecutedMissionPassesValidateWithEvents) {
  const MissionEvents e = events(stream);
  const Simulation sim = simulate(mission15(), e, quick_options());
  ASSERT_EQ(sim.steps.size(), 5u);  // two events at 900 s: one step
  EXPECT_EQ(sim.steps.back().events, "vehicle_lost+new_task");
  EXPECT_EQ(sim.plans.size(), sim.steps.size() + 1);
  const validation::ValidationReport verdict = validation::validate_with_events(mission15(), e, sim.executed);
  EXPECT_TRUE(verdict.valid()) << (verdict.valid() ? "" : validation::format_violation(verdict.violations.front()));
  EXPECT_EQ(sim.flown.failed, 0);
  // Without replanning the new tasks fail, and so does whatever the lost UAV had not reached.
  EXPECT_GE(sim.no_replanning.failed, 2);
  EXPECT_EQ(sim.offline.failed, 0);
  EXPECT_GT(sim.offline.weighted_latency_s, 0.0);
  // Each step after the new tasks serves them.
  EXPECT_EQ(sim.steps[0].before.failed, 1);
  EXPECT_EQ(sim.steps[0].after.failed, 0);
}

// The offline baseline knows every event at 0 but cannot serve a casualty before it is found: each new
// task is reached no earlier than its event (N2, 4.1 km out, could be reached by 300 s from a start at 0).
TEST(Simulate, TheOfflineBaselineReachesNewTasksOnlyOnceFound) {
  const MissionEvents e = events(stream);
  const Simulation sim = simulate(mission15(), e, quick_options());
  std::map<std::string, double> found{{"N1", 200.0}, {"N2", 900.0}};
  int seen = 0;
  for (const Route& r : sim.offline_plan.routes) {
    ASSERT_TRUE(r.arrivals.has_value());
    for (std::size_t i = 0; i < r.tasks.size(); ++i)
      if (const auto it = found.find(r.tasks[i]); it != found.end()) {
        ++seen;
        EXPECT_GE((*r.arrivals)[i], it->second) << r.tasks[i];
      }
  }
  EXPECT_EQ(seen, 2);
}

// What the executed mission flew is physically possible: every turnaround at the base between two sorties
// is held there (a replan during one once found the vehicle creeping out and skipped it), and no new task is
// reached sooner than the earliest any vehicle could from where the fleet stood at its event.
TEST(Simulate, TheExecutedMissionHoldsEachTurnaroundAndNoNewTaskBeatsItsEarliestReach) {
  const MissionEvents e = events(stream);
  const Simulation sim = simulate(mission15(), e, quick_options());
  const Instance world = with_all_tasks(mission15(), timeline_of(mission15(), e));
  int turnarounds = 0;
  for (const Route& r : sim.executed.routes) {
    const auto clock = RouteClock::of(world, r);
    ASSERT_TRUE(clock) << r.vehicle;
    const auto stops = stop_arcs(world, r);
    ASSERT_TRUE(stops) << r.vehicle;
    const double turnaround = world.type_of_vehicle(r.vehicle)->turnaround_s;
    for (std::size_t k = 0; k < stops->tasks.size(); ++k) {
      if (stops->tasks[k] != static_cast<std::size_t>(-1)) continue;
      const double arc = stops->arc_m[k];
      EXPECT_GE(clock->time_leaving_arc(arc) - clock->time_at_arc(arc), turnaround * (1 - 1e-9)) << r.vehicle << " at " << arc;
      ++turnarounds;
    }
  }
  EXPECT_GT(turnarounds, 0);
  // N1, N2, and what the lost uav-2 had not reached by 900 s.
  ASSERT_GE(sim.earliest_reach_s.size(), 2u);
  EXPECT_TRUE(sim.earliest_reach_s.count("N1") && sim.earliest_reach_s.count("N2"));
  for (const Route& r : sim.executed.routes)
    for (std::size_t i = 0; i < r.tasks.size(); ++i)
      if (const auto it = sim.earliest_reach_s.find(r.tasks[i]); it != sim.earliest_reach_s.end()) {
        EXPECT_GE((*r.arrivals)[i], it->second * (1 - 1e-9)) << r.tasks[i];
      }
  EXPECT_GE(sim.forced_delay_s, 0.0);
}

// With spare supplies aboard, a vehicle out may serve a casualty from where it is: the floor allows for it
// (lower than without them at the first event, where both runs stand on the same plan), the executed
// mission still never beats it, and it passes validate --events for that fleet.
TEST(Simulate, WithSpareSuppliesTheExecutedMissionIsValidAndNoNewTaskBeatsItsEarliestReach) {
  const MissionEvents e = events(stream);
  const Simulation spare = simulate(testing::mission15_spare(), e, quick_options());
  const Simulation strict = simulate(mission15(), e, quick_options());
  const validation::ValidationReport verdict = validation::validate_with_events(testing::mission15_spare(), e, spare.executed);
  EXPECT_TRUE(verdict.valid()) << (verdict.valid() ? "" : validation::format_violation(verdict.violations.front()));
  EXPECT_EQ(spare.flown.failed, 0);
  ASSERT_TRUE(spare.earliest_reach_s.count("N1") && strict.earliest_reach_s.count("N1"));
  EXPECT_LT(spare.earliest_reach_s.at("N1"), strict.earliest_reach_s.at("N1"));
  for (const Route& r : spare.executed.routes)
    for (std::size_t i = 0; i < r.tasks.size(); ++i)
      if (const auto it = spare.earliest_reach_s.find(r.tasks[i]); it != spare.earliest_reach_s.end()) {
        EXPECT_GE((*r.arrivals)[i], it->second * (1 - 1e-9)) << r.tasks[i];
      }
}

TEST(Simulate, IsDeterministic) {
  const MissionEvents e = events(stream);
  const Simulation a = simulate(mission15(), e, quick_options());
  const Simulation b = simulate(mission15(), e, quick_options());
  ASSERT_EQ(a.executed.routes.size(), b.executed.routes.size());
  for (std::size_t k = 0; k < a.executed.routes.size(); ++k) {
    EXPECT_EQ(a.executed.routes[k].path, b.executed.routes[k].path);
    EXPECT_EQ(a.executed.routes[k].times, b.executed.routes[k].times);
  }
  EXPECT_EQ(a.flown.weighted_latency_s, b.flown.weighted_latency_s);
}

TEST(Simulate, WithoutEventsTheExecutedMissionIsThePlanAtZero) {
  const Simulation sim = simulate(mission15(), {}, quick_options());
  EXPECT_TRUE(sim.steps.empty());
  EXPECT_EQ(sim.flown.weighted_latency_s, sim.no_replanning.weighted_latency_s);
  EXPECT_EQ(sim.flown.failed, 0);
}

// A task beyond every vehicle's reach (13.4 km out, a UGV's range there and back 25 km) fails, and the step
// that replanned for it names it.
TEST(Simulate, EachStepKeepsItsReplansWarnings) {
  const MissionEvents e = events(R"([
    {"time": 200, "type": "new_task", "task": {"id": "FAR", "position": [9500, 9500], "demand": 1}}
  ])");
  const Simulation sim = simulate(mission15(), e, quick_options());
  ASSERT_EQ(sim.steps.size(), 1u);
  bool named = false;
  for (const std::string& w : sim.steps[0].warnings) named = named || w.find("FAR") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_EQ(sim.flown.failed, 1);
}

}  // namespace
}  // namespace rescueplan::replanning
