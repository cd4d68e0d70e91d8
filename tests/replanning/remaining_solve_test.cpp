// Replanning never returns a plan that breaks a payload or a range: an infeasible solution of the remaining
// problem is relaxed (deadlines first) and solved again, and a task that still does not fit is left out,
// named. The regression fixture is a stream of `bench replan` on mission-15 where a lost UGV's 14.8 kg task
// went onto a 5 kg drone.

#include <gtest/gtest.h>

#include <algorithm>

#include "formulation/geometry_profiles.h"
#include "formulation/plan_io.h"
#include "replanning/remaining_solve.h"
#include "replanning/replan.h"
#include "replanning/servable.h"
#include "replanning_fixture.h"
#include "validation/event_rules.h"

namespace rescueplan::replanning {
namespace {

using testing::data_path;
using testing::mission15;
using testing::quick_options;

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
}

const Route* route_serving(const Plan& plan, const std::string& task) {
  for (const Route& r : plan.routes)
    if (std::count(r.tasks.begin(), r.tasks.end(), task)) return &r;
  return nullptr;
}

// ugv-2 is lost at 540 s with T13 (14.8 kg, deadline 1660 s) aboard; ugv-1, the only other vehicle that can
// carry it, is out until after 3000 s. Every drone could make the deadline but none can carry the load: the
// deadline counted as reachable, and the memetic traded the payload for it.
TEST(RemainingSolve, ALostUgvsHeavyTaskIsNeverPutOnADrone) {
  const MissionEvents e = read_events(data_path("replanning/mission-15-lost-ugv.events.json"), mission15());
  const Plan plan = read_plan(data_path("replanning/mission-15-lost-ugv.plan.json"));
  const Replanned r = replan(mission15(), e, plan, 540.369, quick_options());
  for (const Violation& v : r.report.violations) EXPECT_EQ(v.code, "deadline-missed") << validation::format_violation(v);
  const Route* t13 = route_serving(r.plan, "T13");
  if (t13) {
    EXPECT_EQ(t13->vehicle, "ugv-1");
  } else {
    EXPECT_TRUE(std::count(r.failed.begin(), r.failed.end(), "T13"));
  }
  EXPECT_TRUE(mentions(r.warnings, "T13")) << "the late or dropped task is named";
}

// One drone, one sortie of 5 kg, and 7 kg asked for: no plan serves both tasks.
Instance overloaded() {
  Instance::Data d;
  d.name = "overloaded";
  d.bounds = {{-5000, -5000}, {5000, 5000}};
  d.base = {0, 0};
  VehicleType uav;
  uav.name = "uav-1";
  uav.count = 1;
  uav.speed_mps = 10.0;
  uav.range_m = 1e4;
  uav.payload_kg = 5.0;
  uav.sorties = 1;
  d.vehicle_types = {uav};
  d.tasks = {{"A", {1000, 0}, 4.0, 0.0}, {"B", {0, 1000}, 3.0, 0.0}};
  d.tasks[0].priority = 1.0;
  d.tasks[1].priority = 3.0;
  return Instance(d);
}

TEST(RemainingSolve, LeavesOutTheLowestPriorityTaskWhenNotAllFit) {
  const RemainingPlan r = solve_remaining(overloaded(), quick_options());
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.failed, std::vector<std::string>{"A"});
  EXPECT_TRUE(mentions(r.warnings, "A is left out")) << (r.warnings.empty() ? "" : r.warnings.front());
  ASSERT_NE(route_serving(r.plan, "B"), nullptr);
  EXPECT_EQ(route_serving(r.plan, "A"), nullptr);
}

TEST(RemainingSolve, LiftsADeadlineBeforeLeavingATaskOut) {
  // Two sorties now fit both tasks, but only one by B's deadline of 150 s: B is served first and A after
  // it, or A first and B late; either way both are served and nothing is left out.
  Instance::Data d = overloaded().data();
  d.vehicle_types[0].sorties = 2;
  d.tasks[0].deadline_s = 150.0;
  d.tasks[1].deadline_s = 150.0;
  const RemainingPlan r = solve_remaining(Instance(d), quick_options());
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.failed.empty());
  EXPECT_FALSE(r.relaxed.empty());
  EXPECT_NE(route_serving(r.plan, "A"), nullptr);
  EXPECT_NE(route_serving(r.plan, "B"), nullptr);
}

TEST(Servable, TheEarliestArrivalCountsOnlyVehiclesThatCanCarryTheTask) {
  Instance::Data d = overloaded().data();
  VehicleType ugv = d.vehicle_types[0];
  ugv.name = "ugv-1";
  ugv.kind = VehicleKind::ground;
  ugv.payload_kg = 50.0;
  ugv.speed_mps = 5.0;
  ugv.ready_s = 100.0;
  d.vehicle_types.push_back(ugv);
  const Instance instance(d);
  const GeometryProfiles geometry(instance);
  Task heavy{"H", {1000, 0}, 20.0, 0.0};
  // The drone would be there at 100 s, but only the UGV carries 20 kg: ready at 100 s, 200 s on the way.
  const auto earliest = earliest_arrival_alone(geometry, d.base, d.vehicle_types, heavy);
  ASSERT_TRUE(earliest);
  EXPECT_DOUBLE_EQ(*earliest, 300.0);
  heavy.demand_kg = 60.0;
  EXPECT_FALSE(earliest_arrival_alone(geometry, d.base, d.vehicle_types, heavy));
}

}  // namespace
}  // namespace rescueplan::replanning
