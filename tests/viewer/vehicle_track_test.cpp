#include "viewer/vehicle_track.h"

#include <gtest/gtest.h>

#include "formulation/evaluate.h"
#include "formulation/load_instance.h"
#include "viewer_fixture.h"

namespace rescueplan::viewer {
namespace {

using viewer_testing::mission;
using viewer_testing::speed_plan;
using viewer_testing::times_plan;

// The time at which the track first reaches `p`, at or after sample `from`; the sample's index in `at`.
double first_time_at(const VehicleTrack& track, Point p, std::size_t& at) {
  for (; at < track.samples.size(); ++at)
    if (geometry::distance(track.samples[at].position, p) <= 1e-6) return track.samples[at].time_s;
  ADD_FAILURE() << "never at (" << p.x << ", " << p.y << ")";
  return -1.0;
}

TEST(VehicleTrack, AtCruiseSpeedReachesEveryTaskAtTheEvaluatorsArrivalAndStandsThereForItsService) {
  const Instance instance = mission();
  for (const Route& route : speed_plan().routes) {
    const VehicleTrack track = vehicle_track(instance, route);
    const RouteMetrics m = evaluate_route(instance, route);
    EXPECT_EQ(track.timing, TrackTiming::cruise_speed);
    ASSERT_TRUE(track.stops_located);
    std::size_t at = 0;
    for (std::size_t i = 0; i < route.tasks.size(); ++i) {
      const Task& task = instance.tasks()[*instance.task_index(route.tasks[i])];
      EXPECT_NEAR(first_time_at(track, task.position, at), m.arrivals_s[i], 1e-9) << route.vehicle << " " << task.id;
      if (task.service_time_s > 0) {
        ASSERT_LT(at + 1, track.samples.size());
        EXPECT_LE(geometry::distance(track.samples[at + 1].position, task.position), 1e-6);
        EXPECT_NEAR(track.samples[at + 1].time_s - track.samples[at].time_s, task.service_time_s, 1e-9);
      }
    }
    EXPECT_NEAR(track.samples.back().time_s, m.duration_s, 1e-9) << route.vehicle;
    for (std::size_t i = 1; i < track.samples.size(); ++i) EXPECT_GE(track.samples[i].time_s, track.samples[i - 1].time_s);
  }
}

TEST(VehicleTrack, StandsAtTheBaseForTheTurnaroundBetweenSorties) {
  const Instance instance = mission();
  const Plan plan = speed_plan();
  const auto multi = std::find_if(plan.routes.begin(), plan.routes.end(), [](const Route& r) { return r.sorties.size() > 1; });
  ASSERT_NE(multi, plan.routes.end()) << "the fixture has a route of several sorties";
  const VehicleTrack track = vehicle_track(instance, *multi);
  const RouteMetrics m = evaluate_route(instance, *multi);
  const double turnaround = instance.type_of_vehicle(multi->vehicle)->turnaround_s;
  ASSERT_GT(turnaround, 0.0);
  bool found = false;
  for (std::size_t i = 1; i + 1 < track.samples.size(); ++i)
    if (track.samples[i].position == instance.base() && track.samples[i + 1].position == instance.base()) {
      EXPECT_NEAR(track.samples[i].time_s, m.sortie_end_s[0], 1e-9);
      EXPECT_NEAR(track.samples[i + 1].time_s, m.sortie_start_s[1], 1e-9);
      found = true;
      break;
    }
  EXPECT_TRUE(found);
}

TEST(VehicleTrack, WithASpeedProfileIsThePathAtItsTimes) {
  const Instance instance = mission();
  for (const Route& route : times_plan().routes) {
    const VehicleTrack track = vehicle_track(instance, route);
    EXPECT_EQ(track.timing, TrackTiming::times);
    ASSERT_EQ(track.samples.size(), route.path.size());
    for (std::size_t i = 0; i < route.path.size(); ++i) {
      EXPECT_EQ(track.samples[i].position, route.path[i]);
      EXPECT_EQ(track.samples[i].time_s, (*route.times)[i]);
    }
  }
}

TEST(VehicleTrack, AStopOffThePathLeavesThePathAtCruiseSpeedWithoutDwells) {
  const Instance instance = mission();
  Route route = speed_plan().routes[0];
  route.path[1].x += 50.0;  // the first task is no longer on the path
  const VehicleTrack track = vehicle_track(instance, route);
  EXPECT_FALSE(track.stops_located);
  ASSERT_EQ(track.samples.size(), route.path.size());
  const double speed = instance.type_of_vehicle(route.vehicle)->speed_mps;
  EXPECT_NEAR(track.samples.back().time_s, geometry::length(route.path) / speed, 1e-9);
}

// A CVRPLIB file's distances are the file's, not lengths of the path: the track goes stop to stop, reaching
// each at the evaluator's arrival (A-n32-k5 with 5 vehicles, a plan by `solve --allocation constructive`).
TEST(VehicleTrack, OfABenchmarkFileReachesEachStopAtItsArrival) {
  BenchmarkOptions options;
  options.vehicles = 5;
  const Instance instance = load_instance(std::filesystem::path(RESCUEPLAN_TEST_DATA_DIR) / "benchmarks/cvrp/A-n32-k5.vrp", options);
  const Plan plan = read_plan(viewer_testing::viewer_data("A-n32-k5-plan.json"));
  ASSERT_FALSE(plan.routes.empty());
  for (const Route& route : plan.routes) {
    const VehicleTrack track = vehicle_track(instance, route);
    const RouteMetrics m = evaluate_route(instance, route);
    EXPECT_EQ(track.timing, TrackTiming::stops);
    std::size_t at = 0;
    for (std::size_t i = 0; i < route.tasks.size(); ++i)
      EXPECT_NEAR(first_time_at(track, instance.tasks()[*instance.task_index(route.tasks[i])].position, at),
                  m.arrivals_s[i], 1e-9) << route.vehicle << " " << route.tasks[i];
    EXPECT_EQ(track.samples.back().position, instance.base());
    EXPECT_NEAR(track.samples.back().time_s, m.duration_s, 1e-9);
    // Not the polyline's length: the file's rounded distances differ from it.
    EXPECT_NE(track.samples.back().time_s, geometry::length(route.path) / instance.vehicle_types()[0].speed_mps);
  }
}

TEST(VehicleTrack, ARouteWithoutAPathStaysAtTheBase) {
  const Instance instance = mission();
  Route route;
  route.vehicle = "uav-1";
  const VehicleTrack track = vehicle_track(instance, route);
  ASSERT_EQ(track.samples.size(), 1u);
  EXPECT_EQ(track.samples[0].position, instance.base());
}

}  // namespace
}  // namespace rescueplan::viewer
