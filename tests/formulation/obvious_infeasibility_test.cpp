// obvious_infeasibility: each reason is a proof that no plan exists, and it names what is at fault; an
// instance at exactly its fleet's capacity, or one a plan exists for, gets none.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/benchmark_io.h"
#include "formulation/constructive_check.h"
#include "formulation/instance.h"
#include "formulation/obvious_infeasibility.h"
#include "formulation/scenario_io.h"
#include "tests/formulation/test_data.h"

namespace rescueplan {
namespace {

std::vector<std::string> reasons_of(const Instance& instance, DistanceModel model = DistanceModel::geodesic) {
  return obvious_infeasibility(instance, travel_matrices(instance, model));
}

VehicleType type(const char* name, VehicleKind kind, int count, double range, double payload) {
  VehicleType t;
  t.name = name;
  t.kind = kind;
  t.count = count;
  t.speed_mps = 10.0;
  t.range_m = range;
  t.payload_kg = payload;
  return t;
}

Instance::Data open_map() {
  Instance::Data d;
  d.name = "open";
  d.bounds = {{-10000, -10000}, {10000, 10000}};
  d.base = {0, 0};
  return d;
}

// The regression scenario: 30 tasks needing 196.56 kg, 5 UAVs of 5 kg and 3 UGVs of 50 kg (175 kg).
TEST(ObviousInfeasibility, FleetCapacityBelowTotalDemandIsNamed) {
  const Instance instance = read_scenario(testing::test_data("regressions/memetic-time-limit-infeasible-30.json"));
  const auto reasons = reasons_of(instance);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_EQ(reasons[0], "total demand 196.56 kg exceeds what the whole fleet can carry, 175 kg (count x payload x "
                        "sorties over the vehicle types)");
}

TEST(ObviousInfeasibility, AFeasibleScenarioHasNoReason) {
  const Instance instance = read_scenario(testing::scenario_fixture("Valid"));
  ASSERT_TRUE(constructive_assignment(instance).feasible);
  EXPECT_TRUE(reasons_of(instance).empty());
  EXPECT_TRUE(reasons_of(instance, DistanceModel::euclidean).empty());
}

TEST(ObviousInfeasibility, DemandEqualToCapacityUpToRoundingIsNotAReason) {
  Instance::Data d = open_map();
  d.tasks = {{"A", {100, 0}, 0.1, 0}, {"B", {200, 0}, 0.2, 0}, {"C", {300, 0}, 0.3, 0}};  // 0.6000000000000001 kg
  d.vehicle_types = {type("uav", VehicleKind::air, 1, 5000, 0.6)};
  EXPECT_TRUE(reasons_of(Instance(d)).empty());
  d.tasks[2].demand_kg = 0.31;
  const auto reasons = reasons_of(Instance(d));
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_TRUE(reasons[0].starts_with("total demand 0.61 kg exceeds what the whole fleet can carry, 0.6 kg")) << reasons[0];
}

TEST(ObviousInfeasibility, ATaskNoTypeCanServeAloneIsNamedWithEachTypesReason) {
  Instance::Data d = open_map();
  d.tasks = {{"near", {1000, 0}, 2, 0}, {"far", {3000, 0}, 2, 0}};
  // The UAV's round trip to "far" is 6000 m over its 5000 m range; the UGV could reach it but carries 1 kg;
  // the truck type has no vehicles and does not count.
  d.vehicle_types = {type("uav", VehicleKind::air, 2, 5000, 5), type("ugv", VehicleKind::ground, 1, 8000, 1),
                     type("truck", VehicleKind::ground, 0, 1e6, 100)};
  const auto reasons = reasons_of(Instance(d));
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_EQ(reasons[0], "task far (demand 2 kg) cannot be served by any vehicle type alone (uav: round trip 6000 m over "
                        "range 5000 m; ugv: payload 1 kg)");
}

// T1 is walled in by four "all" discs: no kind reaches it, whatever the range.
TEST(ObviousInfeasibility, ATaskWalledInIsUnreachable) {
  const Instance instance = read_scenario(testing::scenario_fixture("ValidEnclosedTask"));
  EXPECT_EQ(reasons_of(instance), std::vector<std::string>{"task T1 (demand 1 kg) cannot be served by any vehicle type "
                                                           "alone (uav: unreachable by air)"});
}

// A benchmark's matrix need not obey the triangle inequality, so only its capacity is judged: P-n16-k8
// needs 8 trucks of 35; with one, the demand is far over.
TEST(ObviousInfeasibility, BenchmarkFleetTooSmallIsNamed) {
  const auto path = testing::benchmark_file("cvrp/P-n16-k8.vrp");
  EXPECT_TRUE(reasons_of(read_benchmark(path, {})).empty());
  BenchmarkOptions one;
  one.vehicles = 1;
  const auto reasons = reasons_of(read_benchmark(path, one));
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_NE(reasons[0].find("exceeds what the whole fleet can carry, 35 kg"), std::string::npos) << reasons[0];
}

}  // namespace
}  // namespace rescueplan
