// The validator's event rules (validate --events): each catches the plan that breaks it and excuses what
// the events allow.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>

#include "formulation/evaluate.h"
#include "formulation/route_clock.h"
#include "replanning/replan.h"
#include "replanning_fixture.h"
#include "validation/event_rules.h"
#include "validation/violation_code.h"

namespace rescueplan::replanning {
namespace {

using testing::events;
using testing::mission15;
using testing::mission15_plan;
using validation::ViolationCode;

bool has(const validation::ValidationReport& r, ViolationCode code, const std::string& vehicle = "") {
  return std::any_of(r.violations.begin(), r.violations.end(), [&](const Violation& v) {
    return validation::has_code(v, code) && (vehicle.empty() || v.vehicle == vehicle);
  });
}

TEST(EventRules, WithoutEventsTheyAreTheValidatorsVerdict) {
  const validation::ValidationReport a = validation::validate_with_events(mission15(), {}, mission15_plan());
  const validation::ValidationReport b = validation::validate_plan(mission15(), mission15_plan());
  EXPECT_EQ(a.violations.size(), b.violations.size());
  EXPECT_TRUE(a.valid());
}

// An obstacle on the middle of a route's later leg, from a time before the vehicle gets there: the plan
// flown as it was breaks it; the same obstacle from after the route's end binds nothing.
TEST(EventRules, AnObstacleBindsFromItsTimeOn) {
  const Route& r = mission15_plan().routes.front();
  const auto clock = RouteClock::of(mission15(), r);
  const double arc = 0.75 * clock->length_m();
  const geometry::Point p = clock->point_at(arc);
  const std::string obstacle = fmt::format(R"({{"center": [{}, {}], "radius": 100}})", p.x, p.y);
  const double before = clock->time_at_arc(0.5 * clock->length_m());
  const auto early = events(fmt::format(R"([{{"time": {}, "type": "obstacle", "obstacle": {}}}])", before, obstacle));
  EXPECT_TRUE(has(validation::validate_with_events(mission15(), early, mission15_plan()), ViolationCode::clearance, r.vehicle));
  const auto late = events(fmt::format(R"([{{"time": {}, "type": "obstacle", "obstacle": {}}}])", clock->end_s() + 1.0, obstacle));
  EXPECT_FALSE(has(validation::validate_with_events(mission15(), late, mission15_plan()), ViolationCode::clearance, r.vehicle));
}

TEST(EventRules, ALostVehicleMayNotGoOnButNeedNotReturn) {
  const Route& r = mission15_plan().routes.front();
  const auto e = events(fmt::format(R"([{{"time": 100, "type": "vehicle_lost", "vehicle": "{}"}}])", r.vehicle));
  const validation::ValidationReport flown_on = validation::validate_with_events(mission15(), e, mission15_plan());
  EXPECT_TRUE(has(flown_on, ViolationCode::moves_after_loss, r.vehicle));
  // Replanned: it stops where it was at 100 s, away from the base, and that is no violation.
  const Replanned replanned = replan(mission15(), e, mission15_plan(), 100.0, testing::quick_options());
  EXPECT_FALSE(has(replanned.report, ViolationCode::moves_after_loss));
  EXPECT_FALSE(has(replanned.report, ViolationCode::path_not_at_base));
}

// mission-15's plan with a task "N1" (0.5 kg), known at `known_s`, served on the first route's way at `at_s` (the point
// added to the path on its segment, so nothing else moves; N1 after the tasks reached by then).
struct ServedOnTheWay {
  MissionEvents events;
  Plan plan;
  std::string vehicle;
};
ServedOnTheWay served_on_the_way(double at_s, double known_s) {
  const Route& r = mission15_plan().routes.front();
  const auto clock = RouteClock::of(mission15(), r);
  const double arc = clock->arc_at(at_s);
  const geometry::Point p = clock->point_at(arc);
  ServedOnTheWay out{events(fmt::format(R"([{{"time": {}, "type": "new_task", "task": {{"id": "N1", "position": [{}, {}], "demand": 0.5}}}}])",
                                        known_s, p.x, p.y)),
                     mission15_plan(), r.vehicle};
  const auto stops = stop_arcs(mission15(), r);
  std::size_t tasks_before = 0;
  for (std::size_t s = 0; s < stops->tasks.size(); ++s)
    tasks_before += stops->arc_m[s] < arc && stops->tasks[s] != static_cast<std::size_t>(-1);
  for (Route& route : out.plan.routes)
    if (route.vehicle == r.vehicle) {
      std::size_t i = 0;
      while (clock->vertex_arcs()[i] < arc) ++i;
      route.path.insert(route.path.begin() + static_cast<std::ptrdiff_t>(i), p);
      route.tasks.insert(route.tasks.begin() + static_cast<std::ptrdiff_t>(tasks_before), "N1");
      route.sorties.clear();
      route.arrivals.reset();
    }
  out.plan = with_recomputed_metrics(with_all_tasks(mission15(), timeline_of(mission15(), out.events)), out.plan);
  return out;
}

TEST(EventRules, ANewTaskIsNotReachedBeforeItIsKnown) {
  // A plan that "serves" N1 on its way at 200 s, before it was known at 900 s.
  const ServedOnTheWay cheat = served_on_the_way(200.0, 900.0);
  const validation::ValidationReport report = validation::validate_with_events(mission15(), cheat.events, cheat.plan);
  EXPECT_TRUE(has(report, ViolationCode::task_before_release, cheat.vehicle));
  EXPECT_FALSE(has(report, ViolationCode::supplies_not_aboard)) << "one violation for one fault";
}

// N1, found at 100 s, served at 200 s by a vehicle whose sortie left the base at 0: it carries N1's supplies
// only if its type leaves with its whole payload.
TEST(EventRules, ANewTaskOnASortieThatLeftBeforeItWasKnownNeedsSpareSupplies) {
  const ServedOnTheWay late_kit = served_on_the_way(200.0, 100.0);
  const validation::ValidationReport report = validation::validate_with_events(mission15(), late_kit.events, late_kit.plan);
  EXPECT_TRUE(has(report, ViolationCode::supplies_not_aboard, late_kit.vehicle));
  EXPECT_FALSE(has(report, ViolationCode::task_before_release));
  const validation::ValidationReport spare = validation::validate_with_events(testing::mission15_spare(), late_kit.events, late_kit.plan);
  EXPECT_FALSE(has(spare, ViolationCode::supplies_not_aboard));
  EXPECT_FALSE(has(spare, ViolationCode::task_before_release));  // (its payload may be exceeded: not this rule)
  // Known before the sortie left (at 0): its supplies were loaded.
  const ServedOnTheWay known = served_on_the_way(200.0, 0.0);
  EXPECT_FALSE(has(validation::validate_with_events(mission15(), known.events, known.plan), ViolationCode::supplies_not_aboard));
}

TEST(EventRules, ASlowedVehicleMayNotKeepItsSpeed) {
  const Route& r = mission15_plan().routes.front();
  const auto e = events(fmt::format(R"([{{"time": 50, "type": "speed_factor", "vehicle": "{}", "factor": 0.5}}])", r.vehicle));
  EXPECT_TRUE(has(validation::validate_with_events(mission15(), e, mission15_plan()), ViolationCode::times_invalid, r.vehicle));
}

TEST(EventRules, ACancelledTaskNeedNotBeServed) {
  Plan without = mission15_plan();
  Route& r = without.routes.front();
  const std::string id = r.tasks.back();
  const auto e = events(fmt::format(R"([{{"time": 0, "type": "cancel_task", "task": "{}"}}])", id));
  // Served anyway: a warning, not a violation.
  const validation::ValidationReport served = validation::validate_with_events(mission15(), e, without);
  EXPECT_TRUE(served.valid());
  EXPECT_TRUE(std::any_of(served.warnings.begin(), served.warnings.end(), [](const Violation& v) { return v.code == "task-cancelled"; }));
  // Not served: no task-missing for it (the plan's other numbers are wrong now, and reported as such).
  const Replanned dropped = replan(mission15(), e, mission15_plan(), 0.0, testing::quick_options());
  EXPECT_TRUE(dropped.report.valid()) << dropped.plan.reason;
}

}  // namespace
}  // namespace rescueplan::replanning
