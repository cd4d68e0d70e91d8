// The route clock against the evaluator's timing: arrivals, dwells, and where a vehicle is at a time.

#include <gtest/gtest.h>

#include "formulation/evaluate.h"
#include "formulation/route_clock.h"
#include "replanning_inputs.h"

namespace rescueplan::replanning {
namespace {

// One UAV at 10 m/s: A at (100, 0) with a 20 s service, the base between two sorties (30 s turnaround),
// then B at (0, 200).
Instance line() {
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
  return Instance(d);
}

Route two_sorties() {
  Route r;
  r.vehicle = "uav-1";
  r.tasks = {"A", "B"};
  r.sorties = {{"A"}, {"B"}};
  r.path = {{0, 0}, {100, 0}, {0, 0}, {0, 200}, {0, 0}};
  return r;
}

TEST(RouteClock, TimesAnUntimedRouteAsTheEvaluatorDoes) {
  const Instance instance = line();
  const Route r = two_sorties();
  const auto clock = RouteClock::of(instance, r);
  ASSERT_TRUE(clock);
  const RouteMetrics m = evaluate_route(instance, r);
  ASSERT_EQ(m.arrivals_s.size(), 2u);
  EXPECT_DOUBLE_EQ(clock->time_at_arc(100.0), m.arrivals_s[0]);  // 10 s
  EXPECT_DOUBLE_EQ(clock->time_at_arc(400.0), m.arrivals_s[1]);  // 10 + 20 + 10 + 30 + 20 = 90 s
  EXPECT_DOUBLE_EQ(clock->end_s(), m.duration_s);                // 110 s
  EXPECT_DOUBLE_EQ(clock->time_leaving_arc(100.0), 30.0);        // after A's service
  EXPECT_DOUBLE_EQ(clock->time_leaving_arc(200.0), 70.0);        // after the turnaround
  // During A's service it stays at A; on the way back it is halfway at 35 s.
  EXPECT_DOUBLE_EQ(clock->arc_at(25.0), 100.0);
  EXPECT_DOUBLE_EQ(clock->arc_at(35.0), 150.0);
  const geometry::Point p = clock->point_at(clock->arc_at(35.0));
  EXPECT_DOUBLE_EQ(p.x, 50.0);
  EXPECT_DOUBLE_EQ(p.y, 0.0);
  EXPECT_DOUBLE_EQ(clock->arc_at(-5.0), 0.0);
  EXPECT_DOUBLE_EQ(clock->arc_at(1e6), 600.0);
}

TEST(RouteClock, FollowsWrittenTimesAndTheTypesReadyTime) {
  Instance::Data d = line().data();
  d.vehicle_types[0].ready_s = 100.0;
  const Instance late(d);
  const auto clock = RouteClock::of(late, two_sorties());
  ASSERT_TRUE(clock);
  EXPECT_DOUBLE_EQ(clock->start_s(), 100.0);
  EXPECT_DOUBLE_EQ(clock->time_at_arc(100.0), evaluate_route(late, two_sorties()).arrivals_s[0]);

  Route timed = two_sorties();
  timed.times = std::vector<double>{0, 40, 50, 70, 100};
  const auto t = RouteClock::of(line(), timed);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(t->arc_at(20.0), 50.0);
  EXPECT_DOUBLE_EQ(t->time_at_arc(300.0), 60.0);
  timed.times = std::vector<double>{0, 40, 30, 70, 100};  // decreasing
  EXPECT_FALSE(RouteClock::of(line(), timed));
  timed.times = std::vector<double>{0, 40};
  EXPECT_FALSE(RouteClock::of(line(), timed));
}

// B released at 150 s: the UAV, back from A's sortie and turned around at 70 s, would reach it at 90 s; it
// takes the leg slower and arrives at the release, as the evaluator times it.
TEST(RouteClock, ArrivesAtAReleaseAsTheEvaluatorDoes) {
  Instance::Data d = line().data();
  d.tasks[1].release_s = 150.0;
  const Instance released(d);
  const auto clock = RouteClock::of(released, two_sorties());
  ASSERT_TRUE(clock);
  const RouteMetrics m = evaluate_route(released, two_sorties());
  ASSERT_EQ(m.arrivals_s.size(), 2u);
  EXPECT_DOUBLE_EQ(m.arrivals_s[0], 10.0);
  EXPECT_DOUBLE_EQ(m.arrivals_s[1], 150.0);
  EXPECT_DOUBLE_EQ(clock->time_at_arc(400.0), m.arrivals_s[1]);
  EXPECT_DOUBLE_EQ(m.duration_s, 170.0);
  EXPECT_DOUBLE_EQ(clock->end_s(), m.duration_s);
  EXPECT_DOUBLE_EQ(clock->time_leaving_arc(200.0), 70.0);  // it still leaves the base after the turnaround
  EXPECT_DOUBLE_EQ(clock->arc_at(110.0), 300.0);           // halfway to B, at a quarter of its speed
}

}  // namespace
}  // namespace rescueplan::replanning
