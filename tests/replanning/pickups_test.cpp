// Pick-ups from spare supplies: a vehicle out takes a pool task where it reaches it sooner than any vehicle
// from the base, within its spare payload and range left, without making what it carries late, and (weighted
// latency) where the task gains more than its cargo loses.

#include <gtest/gtest.h>

#include "replanning/pickups.h"
#include "open_map.h"

namespace rescueplan::replanning {
namespace {

// The open map (open_map.h); the vehicle out at (5000, 0) at 10 m/s carrying A (priority 1) at (6000, 0),
// with 2 kg spare; a drone at the base ready at `ready_s`, at 20 m/s.
struct OutOnAnOpenMap : testing::OpenMap {
  static Task task(const std::string& id, geometry::Point at, double demand_kg, double priority, double deadline_s = no_deadline) {
    Task t{id, at, demand_kg, 0.0};
    t.priority = priority;
    t.deadline_s = deadline_s;
    return t;
  }
  OutVehicle out(double range_left_m = 1e5, double a_deadline_s = no_deadline) const {
    return {0, &air(), {{5000, 0}, 0.0, {0, 0}, 10.0, range_left_m},
            {task("A", {6000, 0}, 1.0, 1.0, a_deadline_s)}, 2.0};
  }
  std::vector<VehicleType> drone_ready_at(double ready_s) const {
    VehicleType d = instance.vehicle_types()[0];
    d.name = "drone";
    d.speed_mps = 20.0;
    d.ready_s = ready_s;
    return {d};
  }
  std::vector<Pickups> choose(const std::vector<OutVehicle>& out, const std::vector<Task>& pool, double drone_ready_s = 1e4,
                              Objective objective = Objective::latency) const {
    return choose_pickups(out, pool, profiles, {0, 0}, drone_ready_at(drone_ready_s), objective);
  }
};

TEST(Pickups, TakesACasualtyNearItsWayThatNoVehicleFromTheBaseReachesSooner) {
  const OutOnAnOpenMap m;
  // N (priority 9, 1 kg) at (5500, 500): about 70 s away; the drone, ready at 10,000 s, is far later.
  const auto taken = m.choose({m.out()}, {OutOnAnOpenMap::task("N", {5500, 500}, 1.0, 9.0)});
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].taken, std::vector<std::string>{"N"});
  // Priority 9 first: N, then A.
  EXPECT_EQ(taken[0].aboard, (std::vector<std::string>{"N", "A"}));
}

TEST(Pickups, LeavesATaskAVehicleFromTheBaseReachesSooner) {
  const OutOnAnOpenMap m;
  // The drone, ready now, reaches (5500, 500) in about 276 s; from (5000, 0) the vehicle out needs 71 s: it
  // takes it. At (-3000, 0) the drone is there in 150 s, the vehicle out in 800 s: it leaves it.
  const auto near = m.choose({m.out()}, {OutOnAnOpenMap::task("N", {5500, 500}, 1.0, 9.0)}, 0.0);
  EXPECT_EQ(near[0].taken, std::vector<std::string>{"N"});
  const auto far = m.choose({m.out()}, {OutOnAnOpenMap::task("W", {-3000, 0}, 1.0, 9.0)}, 0.0);
  EXPECT_TRUE(far[0].taken.empty());
  EXPECT_TRUE(far[0].aboard.empty());
}

TEST(Pickups, NeedsTheSpareSuppliesAndTheRangeLeft) {
  const OutOnAnOpenMap m;
  const Task heavy = OutOnAnOpenMap::task("H", {5500, 500}, 2.5, 9.0);  // 2.5 kg against 2 kg spare
  EXPECT_TRUE(m.choose({m.out()}, {heavy})[0].taken.empty());
  // Through A and home is 7 km. With N: 7.41 km by N first (the best under latency), 7.23 km by A first: a
  // range left of 7.1 km forbids it; 7.3 km allows it, A first.
  const Task n = OutOnAnOpenMap::task("N", {5500, 500}, 1.0, 9.0);
  EXPECT_TRUE(m.choose({m.out(7100.0)}, {n})[0].taken.empty());
  const auto within = m.choose({m.out(7300.0)}, {n});
  EXPECT_EQ(within[0].taken, std::vector<std::string>{"N"});
  EXPECT_EQ(within[0].aboard, (std::vector<std::string>{"A", "N"}));
  EXPECT_EQ(m.choose({m.out(7500.0)}, {n})[0].aboard, (std::vector<std::string>{"N", "A"}));
  // Two tasks of 1 kg and 1.5 kg: the spare carries the first (priority 9) only.
  const auto both = m.choose({m.out()}, {OutOnAnOpenMap::task("M", {5600, -300}, 1.5, 3.0), n});
  EXPECT_EQ(both[0].taken, std::vector<std::string>{"N"});
}

TEST(Pickups, MakesNothingItCarriesLateAndWeighsWhatItsCargoLoses) {
  const OutOnAnOpenMap m;
  // A is due at 100.5 s, reached at 100 s directly: no pick-up before it may delay it.
  const Task n = OutOnAnOpenMap::task("N", {5500, 500}, 1.0, 9.0);
  const auto late = m.choose({m.out(1e5, 100.5)}, {n});
  ASSERT_EQ(late[0].taken.size(), 1u) << "taken after A, which keeps A on time";
  EXPECT_EQ(late[0].aboard, (std::vector<std::string>{"A", "N"}));
  // L at (4250, 0), behind the vehicle: first (the best order) at 75 s, against 212.5 s by the drone ready
  // now, but it delays A (priority 1) by 150 s. At priority 1 the gain (137.5) is less: not taken; at
  // priority 9 it is (1,237.5).
  EXPECT_TRUE(m.choose({m.out()}, {OutOnAnOpenMap::task("L", {4250, 0}, 1.0, 1.0)}, 0.0)[0].taken.empty());
  EXPECT_EQ(m.choose({m.out()}, {OutOnAnOpenMap::task("L", {4250, 0}, 1.0, 9.0)}, 0.0)[0].taken, std::vector<std::string>{"L"});
  // Under makespan only sooner counts: the shortest way home is by A, then L at 275 s, later than the drone
  // ready now (212.5 s), sooner than the drone ready at 100 s (312.5 s).
  const Task minor = OutOnAnOpenMap::task("L", {4250, 0}, 1.0, 1.0);
  EXPECT_TRUE(m.choose({m.out()}, {minor}, 0.0, Objective::makespan)[0].taken.empty());
  const auto by_a = m.choose({m.out()}, {minor}, 100.0, Objective::makespan);
  EXPECT_EQ(by_a[0].aboard, (std::vector<std::string>{"A", "L"}));
}

}  // namespace
}  // namespace rescueplan::replanning
