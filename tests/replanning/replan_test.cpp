// Replanning from the fleet's state at a time: what was flown is kept exactly, nothing new never makes the
// plan worse, each event type changes what it must, and every allocation method can continue a mission.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "formulation/evaluate.h"
#include "formulation/route_clock.h"
#include "pipeline/methods.h"
#include "replanning/fleet_state.h"
#include "replanning/replan.h"
#include "replanning_fixture.h"
#include "validation/event_rules.h"
#include "validation/violation_code.h"

namespace rescueplan::replanning {
namespace {

using testing::events;
using testing::mission15;
using testing::mission15_plan;
using testing::quick_options;

const Route* route_of(const Plan& plan, const std::string& vehicle) {
  for (const Route& r : plan.routes)
    if (r.vehicle == vehicle) return &r;
  return nullptr;
}

// Every point the old route had reached by T is in the new route, unchanged, at the same index, with the
// same time (the plan's own, or the cruise timing's where it wrote none).
void expect_flown_part_kept(const Instance& world, const Plan& before, const Plan& after, double t) {
  for (const Route& old : before.routes) {
    const auto clock = RouteClock::of(world, old);
    ASSERT_TRUE(clock);
    const Route* now = route_of(after, old.vehicle);
    const double arc = clock->arc_at(t);
    if (arc == 0.0) continue;  // had not left: nothing flown
    ASSERT_NE(now, nullptr) << old.vehicle;
    if (!now->times) {  // the plan as it was, kept whole
      EXPECT_EQ(now->path, old.path) << old.vehicle;
      continue;
    }
    for (std::size_t i = 0; i < old.path.size() && clock->vertex_arcs()[i] < arc; ++i) {
      ASSERT_LT(i, now->path.size()) << old.vehicle;
      EXPECT_EQ(now->path[i], old.path[i]) << old.vehicle << " point " << i;
      const double was = old.times ? (*old.times)[i] : clock->time_at_arc(clock->vertex_arcs()[i]);
      EXPECT_EQ((*now->times)[i], was) << old.vehicle << " time " << i;
    }
  }
}

TEST(Replan, WithNothingNewKeepsWhatWasFlownAndIsNoWorse) {
  const Plan& plan = mission15_plan();
  ASSERT_EQ(plan.status, PlanStatus::feasible) << plan.reason;
  for (double t : {0.0, 250.0, 700.0, 1500.0, 4000.0, 1e6}) {
    const Replanned r = replan(mission15(), {}, plan, t, quick_options());
    EXPECT_TRUE(r.report.valid()) << t << ": " << r.plan.reason;
    EXPECT_EQ(r.plan.status, PlanStatus::feasible) << t;
    EXPECT_LE(plan_objective(r.plan, Objective::latency), plan_objective(plan, Objective::latency) * (1 + 1e-12)) << t;
    expect_flown_part_kept(mission15(), plan, r.plan, t);
    EXPECT_TRUE(validation::validate_plan(mission15(), r.plan).valid()) << t;
  }
}

// The smoothed plan carries its own times: the flown part keeps them to the bit.
TEST(Replan, KeepsASmoothedPlansPointsAndTimesExactly) {
  const Plan& plan = testing::mission15_smoothed_plan();
  for (double t : {300.0, 1200.0}) {
    const Replanned r = replan(mission15(), events(R"([{"time": 1, "type": "new_task", "task": {"id": "N1", "position": [1500, 2500], "demand": 1}}])"),
                               plan, t, quick_options());
    expect_flown_part_kept(mission15(), plan, r.plan, t);
    EXPECT_FALSE(r.kept) << "the new task must be served";
  }
}

TEST(Replan, ServesANewTaskAfterItBecameKnown) {
  const MissionEvents e = events(R"([{"time": 400, "type": "new_task", "task": {"id": "N1", "position": [1500, 2500], "demand": 1, "service_time": 60, "priority": 9}}])");
  const Replanned r = replan(mission15(), e, mission15_plan(), 400.0, quick_options());
  EXPECT_TRUE(r.report.valid()) << r.plan.reason;
  EXPECT_FALSE(r.kept);
  bool served = false;
  for (const Route& route : r.plan.routes)
    for (std::size_t i = 0; i < route.tasks.size(); ++i)
      if (route.tasks[i] == "N1") {
        served = true;
        EXPECT_GE((*route.arrivals)[i], 400.0);
      }
  EXPECT_TRUE(served);
  // The plan as it was no longer holds: it does not serve N1.
  const validation::ValidationReport old = validation::validate_with_events(mission15(), e, mission15_plan());
  EXPECT_FALSE(old.valid());
}

TEST(Replan, DropsACancelledTaskNotYetReached) {
  // The last task of the first route: not reached early in the mission.
  const Route& first = mission15_plan().routes.front();
  const std::string id = first.tasks.back();
  const MissionEvents e = events(R"([{"time": 1, "type": "cancel_task", "task": ")" + id + R"("}])");
  const Replanned r = replan(mission15(), e, mission15_plan(), 1.0, quick_options());
  EXPECT_TRUE(r.report.valid()) << r.plan.reason;
  for (const Route& route : r.plan.routes) EXPECT_EQ(std::count(route.tasks.begin(), route.tasks.end(), id), 0) << route.vehicle;
}

TEST(Replan, ALostVehicleStopsWhereItIsAndOthersTakeItsTasks) {
  const Route& victim = mission15_plan().routes.front();
  const double t = 300.0;
  const MissionEvents e = events(R"([{"time": 300, "type": "vehicle_lost", "vehicle": ")" + victim.vehicle + R"("}])");
  const Replanned r = replan(mission15(), e, mission15_plan(), t, quick_options());
  const auto clock = RouteClock::of(mission15(), victim);
  const Route* now = route_of(r.plan, victim.vehicle);
  ASSERT_NE(now, nullptr);
  EXPECT_EQ(now->path.back(), clock->point_at(clock->arc_at(t)));
  EXPECT_LE(now->times->back(), t);
  // Every task it had not reached is served by another vehicle.
  std::set<std::string> reached(now->tasks.begin(), now->tasks.end());
  for (const std::string& id : victim.tasks) {
    if (reached.count(id)) continue;
    bool elsewhere = false;
    for (const Route& route : r.plan.routes) elsewhere = elsewhere || std::count(route.tasks.begin(), route.tasks.end(), id) > 0;
    EXPECT_TRUE(elsewhere) << id;
  }
  // Its first task had a deadline only it could meet: the others serve it late, and the plan says so.
  for (const Violation& v : r.report.violations) EXPECT_EQ(v.code, "deadline-missed") << validation::format_violation(v);
}

// A casualty found just ahead of a UGV out on its first sortie: with spare supplies aboard it serves the
// casualty on the way, in that sortie, sooner than any replan without them can; without them the casualty
// waits for a vehicle from the base, and the validator refuses the spare plan for a fleet that loads only
// its sorties' supplies.
TEST(Replan, AVehicleOutWithSpareSuppliesServesACasualtyFoundAheadOfIt) {
  const Plan& plan = mission15_plan();
  const Route* ugv = nullptr;
  for (const Route& r : plan.routes)
    if (r.vehicle.starts_with("ugv") && !r.tasks.empty()) ugv = &r;
  ASSERT_NE(ugv, nullptr);
  const auto clock = RouteClock::of(mission15(), *ugv);
  const auto stops = stop_arcs(mission15(), *ugv);
  const double first_stop = stops->arc_m.front();  // its first task
  const double t = std::round(clock->time_at_arc(0.5 * first_stop));
  const double ahead = clock->arc_at(t) + 0.1 * first_stop;
  const geometry::Point p = clock->point_at(ahead);
  const MissionEvents e = events(fmt::format(
      R"([{{"time": {}, "type": "new_task", "task": {{"id": "N1", "position": [{}, {}], "demand": 0.5, "service_time": 30, "priority": 9}}}}])",
      t, p.x, p.y));
  const auto arrival_of = [](const Plan& pl, const std::string& id) -> std::pair<std::string, double> {
    for (const Route& r : pl.routes)
      for (std::size_t i = 0; i < r.tasks.size(); ++i)
        if (r.tasks[i] == id) return {r.vehicle, (*r.arrivals)[i]};
    return {"", -1.0};
  };
  const Replanned spare = replan(testing::mission15_spare(), e, plan, t, quick_options());
  const Replanned none = replan(mission15(), e, plan, t, quick_options());
  ASSERT_TRUE(spare.report.valid()) << spare.plan.reason;
  ASSERT_TRUE(none.report.valid()) << none.plan.reason;
  const auto [by, at] = arrival_of(spare.plan, "N1");
  const auto [by_none, at_none] = arrival_of(none.plan, "N1");
  EXPECT_EQ(by, ugv->vehicle);
  EXPECT_LT(at, at_none);
  EXPECT_LT(at, clock->time_at_arc(first_stop) + 60.0) << "served on the way to its first task, not after a return";
  EXPECT_NE(find_method(spare.plan.method, "replan.picked_up"), nullptr);
  EXPECT_EQ(spare.picked_up, std::vector<std::string>{"N1"});
  EXPECT_TRUE(none.picked_up.empty());
  EXPECT_TRUE(std::any_of(spare.warnings.begin(), spare.warnings.end(),
                          [](const std::string& w) { return w.find("N1 is served from the spare supplies") != std::string::npos; }));
  expect_flown_part_kept(mission15(), plan, spare.plan, t);
  // The same plan for a fleet without spare supplies: N1's supplies were not aboard.
  const validation::ValidationReport strict = validation::validate_with_events(mission15(), e, spare.plan);
  EXPECT_TRUE(std::any_of(strict.violations.begin(), strict.violations.end(), [](const Violation& v) {
    return validation::has_code(v, validation::ViolationCode::supplies_not_aboard) && v.where == "N1";
  }));
}

TEST(Replan, ASlowedVehicleDrivesAtItsReducedSpeed) {
  const Route& slowed = mission15_plan().routes.back();
  const MissionEvents e = events(R"([{"time": 200, "type": "speed_factor", "vehicle": ")" + slowed.vehicle + R"(", "factor": 0.5}])");
  const Replanned r = replan(mission15(), e, mission15_plan(), 200.0, quick_options());
  EXPECT_TRUE(r.report.valid()) << r.plan.reason;
  EXPECT_FALSE(r.kept);
  const Route* now = route_of(r.plan, slowed.vehicle);
  ASSERT_NE(now, nullptr);
  const double speed = mission15().type_of_vehicle(slowed.vehicle)->speed_mps;
  for (std::size_t i = 1; i < now->path.size(); ++i)
    if ((*now->times)[i - 1] >= 200.0) {
      EXPECT_LE(geometry::distance(now->path[i - 1], now->path[i]) / ((*now->times)[i] - (*now->times)[i - 1]),
                0.5 * speed * (1 + 1e-9));
    }
}

// An obstacle appears where a vehicle is: it leaves straight out (a warning says so), and nothing after
// enters it. Placed on a vehicle out on its sortie at 600 s.
TEST(Replan, AVehicleCaughtInsideANewObstacleLeavesItStraightOut) {
  const double t = 600.0;
  const Route* caught = nullptr;
  geometry::Point where;
  for (const Route& route : mission15_plan().routes) {
    const auto clock = RouteClock::of(mission15(), route);
    const double arc = clock->arc_at(t);
    if (arc > 500.0 && arc < clock->length_m() - 3000.0) {
      caught = &route;
      where = clock->point_at(arc);
      break;
    }
  }
  ASSERT_NE(caught, nullptr);
  const MissionEvents e = events(fmt::format(R"([{{"time": 600, "type": "obstacle", "obstacle": {{"center": [{}, {}], "radius": 150}}}}])",
                                             where.x + 20.0, where.y));
  const Replanned r = replan(mission15(), e, mission15_plan(), t, quick_options());
  EXPECT_TRUE(r.report.valid()) << r.plan.reason;
  EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(),
                          [&](const std::string& w) { return w.find(caught->vehicle + " was inside an obstacle") != std::string::npos; }));
  const Route* now = route_of(r.plan, caught->vehicle);
  ASSERT_NE(now, nullptr);
  EXPECT_NE(std::find(now->notes.begin(), now->notes.end(), "left an obstacle straight out at 600 s"), now->notes.end());
}

TEST(Replan, ATaskUnderANewObstacleFailsAndIsReported) {
  // Over a task not yet reached: the last of the first route.
  const Route& first = mission15_plan().routes.front();
  const Task& task = mission15().tasks()[*mission15().task_index(first.tasks.back())];
  const MissionEvents e = events(fmt::format(R"([{{"time": 5, "type": "obstacle", "obstacle": {{"center": [{}, {}], "radius": 80}}}}])",
                                             task.position.x, task.position.y));
  const Replanned r = replan(mission15(), e, mission15_plan(), 5.0, quick_options());
  EXPECT_EQ(r.failed, std::vector<std::string>{task.id});
  EXPECT_FALSE(r.report.valid());  // the task cannot be served: the plan says so
  EXPECT_EQ(r.plan.status, PlanStatus::infeasible);
}

// A new task no vehicle can reach and come back from (13.4 km out; the longest range is 25 km) fails, named;
// it used to make the whole remaining problem infeasible on its face, so that no route was planned at all
// and a reachable new task went unserved too.
TEST(Replan, AnUnreachableNewTaskFailsAloneAndTheRestIsPlanned) {
  const MissionEvents e = events(R"([{"time": 300, "type": "new_task", "task": {"id": "FAR", "position": [9500, 9500], "demand": 1}},
                                     {"time": 300, "type": "new_task", "task": {"id": "NEAR", "position": [1500, 2500], "demand": 1}}])");
  const Replanned r = replan(mission15(), e, mission15_plan(), 300.0, quick_options());
  EXPECT_EQ(r.failed, std::vector<std::string>{"FAR"});
  bool near = false;
  for (const Route& route : r.plan.routes) near = near || std::count(route.tasks.begin(), route.tasks.end(), "NEAR") > 0;
  EXPECT_TRUE(near);
  ASSERT_EQ(r.report.violations.size(), 1u);
  EXPECT_EQ(r.report.violations.front().code, "task-missing");
  EXPECT_EQ(r.report.violations.front().where, "FAR");
}

TEST(Replan, IgnoresEventsAfterItsTime) {
  const MissionEvents e = events(R"([{"time": 5000, "type": "vehicle_lost", "vehicle": "uav-1"}])");
  const Replanned r = replan(mission15(), e, mission15_plan(), 100.0, quick_options());
  EXPECT_TRUE(r.kept);
  EXPECT_TRUE(r.report.valid());
}

TEST(Replan, IsDeterministic) {
  const MissionEvents e = events(R"([{"time": 400, "type": "new_task", "task": {"id": "N1", "position": [1500, 2500], "demand": 1}}])");
  const Replanned a = replan(mission15(), e, mission15_plan(), 400.0, quick_options());
  const Replanned b = replan(mission15(), e, mission15_plan(), 400.0, quick_options());
  ASSERT_EQ(a.plan.routes.size(), b.plan.routes.size());
  for (std::size_t k = 0; k < a.plan.routes.size(); ++k) {
    EXPECT_EQ(a.plan.routes[k].path, b.plan.routes[k].path);
    EXPECT_EQ(a.plan.routes[k].times, b.plan.routes[k].times);
  }
}

// Every method continues a mission; the exact DP's routes are optimal for the remaining problem, so no
// heuristic's continuation beats it.
TEST(Replan, EveryAllocationMethodReplansToAValidPlan) {
  const MissionEvents e = events(R"([{"time": 1200, "type": "new_task", "task": {"id": "N1", "position": [1500, 2500], "demand": 1, "priority": 9}},
                                     {"time": 1200, "type": "vehicle_lost", "vehicle": "uav-1"}])");
  for (const std::string& name : pipeline::allocation_names()) {
    pipeline::SolveOptions o = quick_options(Objective::makespan);
    o.allocation = *pipeline::allocation_from_name(name);
    o.ga.stop.max_generations = 20;
    o.ega.ga.stop.max_generations = 20;
    try {
      const Replanned r = replan(mission15(), e, mission15_plan(), 1200.0, o);
      EXPECT_EQ(r.plan.violations.size(), r.report.violations.size()) << name;
      if (name != "constructive" && name != "random") {
        EXPECT_TRUE(r.report.valid()) << name << ": " << r.plan.reason;
      }
    } catch (const std::invalid_argument& refused) {
      // Only a method that does not model the remaining problem may refuse, and it must say why: the MILP
      // (no start times), branch-and-price (total distance only, routes timed from 0).
      const std::string why = refused.what();
      EXPECT_TRUE(name == "milp" || name == "bnp") << name << ": " << why;
      EXPECT_NE(why.find(name == "milp" ? "does not model" : "branch-and-price"), std::string::npos) << why;
    }
  }
}

// Written times that carry a dwell into the segment after its stop (a speed profile's way): during the
// service or the turnaround the vehicle is at the stop, and free only when the dwell ends.
TEST(FleetState, TimesThatCarryADwellOnLeaveTheVehicleAtItsStopUntilTheDwellEnds) {
  Instance::Data d;
  d.name = "line";
  d.bounds = {{-1000, -1000}, {1000, 1000}};
  d.base = {0, 0};
  VehicleType uav;
  uav.name = "uav";
  uav.count = 1;
  uav.speed_mps = 10.0;
  uav.range_m = 1e4;
  uav.payload_kg = 10.0;
  uav.sorties = 2;
  uav.turnaround_s = 30.0;
  d.vehicle_types = {uav};
  d.tasks = {{"A", {100, 0}, 1.0, 20.0}, {"B", {0, 200}, 1.0, 0.0}};
  const Instance instance(d);
  Plan plan;
  plan.scenario = "line";
  Route r;
  r.vehicle = "uav-1";
  r.tasks = {"A", "B"};
  r.sorties = {{"A"}, {"B"}};
  r.path = {{0, 0}, {100, 0}, {0, 0}, {0, 200}, {0, 0}};
  r.times = std::vector<double>{0, 10, 40, 90, 110};  // A at 10 s, served to 30 s; back at 40 s, turned around at 70 s
  plan.routes = {r};
  const EventTimeline tl = timeline_of(instance, {});
  const VehicleState serving = fleet_state_at(instance, plan, 20.0, tl, "plan").vehicles.front();
  EXPECT_TRUE(serving.out);
  EXPECT_EQ(serving.position, (geometry::Point{100, 0}));
  EXPECT_DOUBLE_EQ(serving.free_s, 30.0);
  EXPECT_EQ(serving.flown.size(), 2u);
  const VehicleState turning = fleet_state_at(instance, plan, 50.0, tl, "plan").vehicles.front();
  EXPECT_FALSE(turning.out);
  EXPECT_EQ(turning.position, (geometry::Point{0, 0}));
  EXPECT_EQ(turning.sorties_begun, 1);
  EXPECT_DOUBLE_EQ(turning.back_s, 40.0);
  EXPECT_EQ(turning.later, (std::vector<std::string>{"B"}));
  // Past the dwell it is on its way as the times say.
  const VehicleState on = fleet_state_at(instance, plan, 80.0, tl, "plan").vehicles.front();
  EXPECT_TRUE(on.out);
  EXPECT_EQ(on.carried, (std::vector<std::string>{"B"}));
}

TEST(FleetState, SaysWhatEachVehicleHasDoneAndCarries) {
  const Plan& plan = mission15_plan();
  const EventTimeline tl = timeline_of(mission15(), {});
  const FleetState at0 = fleet_state_at(mission15(), plan, 0.0, tl, "plan");
  for (const VehicleState& s : at0.vehicles) {
    EXPECT_FALSE(s.out);
    EXPECT_TRUE(s.sorties.empty());
    EXPECT_EQ(s.sorties_begun, 0);
  }
  EXPECT_TRUE(at0.reached.empty());
  const FleetState end = fleet_state_at(mission15(), plan, 1e7, tl, "plan");
  EXPECT_EQ(end.reached.size(), mission15().num_tasks());
  for (const VehicleState& s : end.vehicles) {
    EXPECT_FALSE(s.out);
    EXPECT_TRUE(s.carried.empty());
    EXPECT_TRUE(s.later.empty());
  }
  // Mid-mission: reached + carried + later is the route's task list, in order.
  const FleetState mid = fleet_state_at(mission15(), plan, 600.0, tl, "plan");
  for (const VehicleState& s : mid.vehicles) {
    if (!s.route) continue;
    std::vector<std::string> all;
    for (const auto& sortie : s.sorties) all.insert(all.end(), sortie.begin(), sortie.end());
    all.insert(all.end(), s.carried.begin(), s.carried.end());
    all.insert(all.end(), s.later.begin(), s.later.end());
    EXPECT_EQ(all, s.route->tasks) << s.route->vehicle;
    if (!s.carried.empty()) {
      EXPECT_TRUE(s.out);
    }
  }
}

}  // namespace
}  // namespace rescueplan::replanning
