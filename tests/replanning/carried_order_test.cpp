// The order a vehicle out on a sortie serves what it carries in: the best under the objective, unless that
// flies beyond the range left or makes a task late that the planned order reaches in time; and a carried
// task handed over to a vehicle that serves it sooner.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <map>

#include "formulation/evaluate.h"
#include "formulation/geometry_profiles.h"
#include "replanning/replan.h"
#include "replanning/carried_order.h"
#include "open_map.h"

namespace rescueplan::replanning {
namespace {

using testing::OpenMap;

Task task(const std::string& id, geometry::Point at, double priority, double deadline_s = no_deadline) {
  Task t{id, at, 1.0, 0.0};
  t.priority = priority;
  t.deadline_s = deadline_s;
  return t;
}

// Planned: A (priority 1) 1 km east, then B (priority 9) 4 km west: 1 x 100 s + 9 x 600 s. B first is
// 9 x 400 s + 1 x 900 s, but flies 11 km instead of 9 km.
std::vector<Task> minor_first(double a_deadline_s = no_deadline) {
  return {task("A", {2000, 0}, 1.0, a_deadline_s), task("B", {-3000, 0}, 9.0)};
}

TEST(CarriedOrder, ServesTheHighestPriorityFirstWhenThatLowersTheWeightedLatency) {
  const OpenMap map;
  EXPECT_EQ(carried_order(map.air(), map.leg(12000.0), minor_first(), Objective::latency), (std::vector<std::size_t>{1, 0}));
}

TEST(CarriedOrder, KeepsThePlannedOrderWhenTheBestFliesBeyondTheRangeLeft) {
  const OpenMap map;
  EXPECT_EQ(carried_order(map.air(), map.leg(10000.0), minor_first(), Objective::latency), (std::vector<std::size_t>{0, 1}));
}

TEST(CarriedOrder, KeepsThePlannedOrderWhenTheBestMakesATaskLate) {
  const OpenMap map;  // A is reached at 100 s as planned, at 900 s after B
  EXPECT_EQ(carried_order(map.air(), map.leg(12000.0), minor_first(150.0), Objective::latency), (std::vector<std::size_t>{0, 1}));
}

TEST(CarriedOrder, ShortensTheWayBackUnderTheDistanceObjective) {
  const OpenMap map;
  // Planned: 5 km east, back to 1.1 km, out to 3 km, home: 12.8 km. Sweeping east and back is 9 km.
  const std::vector<Task> tasks{task("A", {5000, 0}, 1.0), task("B", {1100, 0}, 1.0), task("C", {3000, 0}, 1.0)};
  const std::vector<std::size_t> order = carried_order(map.air(), map.leg(1e5), tasks, Objective::distance);
  ASSERT_EQ(order.size(), 3u);
  geometry::Point at{1000, 0};
  double length = 0.0;
  for (std::size_t k : order) length += geometry::distance(at, tasks[k].position), at = tasks[k].position;
  length += geometry::distance(at, {0, 0});
  EXPECT_NEAR(length, 9000.0, 1e-6);
}

TEST(CarriedOrder, KeepsThePlannedOrderOfMoreTasksThanItOrdersExactly) {
  const OpenMap map;
  std::vector<Task> tasks;  // far ones first: any sweep would be better
  for (std::size_t k = 0; k <= max_carried_exact; ++k)
    tasks.push_back(task(fmt::format("T{}", k), {1000.0 + 400.0 * static_cast<double>(max_carried_exact - k), 500.0}, 1.0 + static_cast<double>(k)));
  std::vector<std::size_t> planned(tasks.size());
  for (std::size_t k = 0; k < planned.size(); ++k) planned[k] = k;
  EXPECT_EQ(carried_order(map.air(), map.leg(1e5), tasks, Objective::latency), planned);
  tasks.pop_back();  // within the exact size it is reordered
  planned.pop_back();
  EXPECT_NE(carried_order(map.air(), map.leg(1e5), tasks, Objective::latency), planned);
}

// A slow UGV out with A (4 km east, 10 kg) and B (3 km north of A) aboard; a fast drone idle at the base. The
// drone serves B long before the UGV would: the UGV hands it over.
TEST(Replan, HandsACarriedTaskOverToAVehicleThatServesItSooner) {
  Instance::Data d;
  d.name = "hand-over";
  d.bounds = {{-10000, -10000}, {10000, 10000}};
  d.base = {0, 0};
  VehicleType ugv;
  ugv.name = "ugv";
  ugv.kind = VehicleKind::ground;
  ugv.count = 1;
  ugv.speed_mps = 2.0;
  ugv.range_m = 1e5;
  ugv.payload_kg = 50.0;
  VehicleType uav = ugv;
  uav.name = "uav";
  uav.kind = VehicleKind::air;
  uav.speed_mps = 20.0;
  uav.payload_kg = 5.0;
  d.vehicle_types = {ugv, uav};
  d.tasks = {task("A", {4000, 0}, 1.0), task("B", {4000, 3000}, 9.0)};
  d.tasks[0].demand_kg = 10.0;  // too heavy for the drone
  const Instance scenario(d);
  Plan plan;
  plan.scenario = "hand-over";
  Route r;
  r.vehicle = "ugv-1";
  r.tasks = {"A", "B"};
  r.path = {{0, 0}, {4000, 0}, {4000, 3000}, {0, 0}};
  plan.routes = {r};
  plan = with_recomputed_metrics(scenario, plan);
  pipeline::SolveOptions o;
  o.allocation = pipeline::Allocation::memetic;
  o.objective = Objective::latency;
  o.smoothing = pipeline::Smoothing::none;
  o.memetic.max_iterations = 100;
  o.memetic.max_iterations_no_improvement = 50;
  const Replanned out = replan(scenario, {}, plan, 100.0, o);
  EXPECT_TRUE(out.report.valid()) << out.plan.reason;
  ASSERT_FALSE(out.kept);
  std::map<std::string, std::string> served_by;
  for (const Route& route : out.plan.routes)
    for (const std::string& id : route.tasks) served_by[id] = route.vehicle;
  EXPECT_EQ(served_by["A"], "ugv-1");
  EXPECT_EQ(served_by["B"], "uav-1");
  EXPECT_LT(plan_objective(out.plan, Objective::latency), plan_objective(plan, Objective::latency));
}

}  // namespace
}  // namespace rescueplan::replanning
