// GeometryProfiles: one graph, field and matrix per vehicle kind, the same figures the travel matrices and
// the legs used when each built its own.

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/benchmark_io.h"
#include "formulation/geometry_profiles.h"
#include "formulation/scenario_io.h"
#include "formulation/travel_matrices.h"
#include "geometry/shortest_paths.h"
#include "tests/formulation/test_data.h"

namespace rescueplan {
namespace {

std::vector<geometry::Point> locations(const Instance& instance) {
  std::vector<geometry::Point> points;
  for (std::size_t i = 0; i <= instance.num_tasks(); ++i) points.push_back(instance.location(i));
  return points;
}

// Valid.json: one obstacle that blocks all, one that blocks only the ground.
TEST(GeometryProfiles, EachKindHasTheGeodesicsOfItsOwnDiscs) {
  const Instance instance = read_scenario(testing::scenario_fixture("Valid"));
  const GeometryProfiles profiles(instance);
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground}) {
    const KindGeometry& profile = profiles.of(kind);
    EXPECT_EQ(profile.kind(), kind);
    EXPECT_EQ(profile.field().discs(), instance.blocking_discs(kind));
    const DistanceMatrix alone = geometry::ShortestPaths(instance.blocking_discs(kind)).distance_matrix(locations(instance));
    EXPECT_EQ(profile.matrix(), alone);
    EXPECT_EQ(profile.paths().statistics().discs, geometry::ShortestPaths(instance.blocking_discs(kind)).statistics().discs);
  }
  // The ground-only obstacle at (-500, -500): the ground field has one disc more than the air field.
  EXPECT_EQ(profiles.of(VehicleKind::ground).field().discs().size(), 2u);
  EXPECT_EQ(profiles.of(VehicleKind::air).field().discs().size(), 1u);
}

// A replan's remaining problem is on the replan's map: its profiles share the map's graphs and compute only
// their matrices, the same as built alone; on other obstacles the graphs are refused.
TEST(GeometryProfiles, ProfilesOnTheSameMapShareItsGraphsAndGiveTheSameMatrices) {
  const Instance instance = read_scenario(testing::scenario_fixture("Valid"));
  Instance::Data map_data = instance.data();
  map_data.tasks.clear();
  const GeometryProfiles map(Instance(std::move(map_data)));
  const GeometryProfiles shared(instance, map);
  const GeometryProfiles alone(instance);
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground}) {
    EXPECT_EQ(shared.of(kind).kind(), kind);
    EXPECT_EQ(shared.of(kind).matrix(), alone.of(kind).matrix());
    EXPECT_EQ(shared.of(kind).field().discs(), instance.blocking_discs(kind));
  }
  Instance::Data other = instance.data();
  other.obstacles.pop_back();
  EXPECT_THROW(GeometryProfiles(Instance(std::move(other)), map), std::invalid_argument);
}

TEST(GeometryProfiles, TravelMatricesReadOffTheProfilesEqualTheSelfBuiltOnes) {
  const Instance instance = read_scenario(testing::scenario_fixture("Valid"));
  const GeometryProfiles profiles(instance);
  for (DistanceModel model : {DistanceModel::geodesic, DistanceModel::euclidean}) {
    const TravelMatrices shared = travel_matrices(instance, profiles, model);
    const TravelMatrices alone = travel_matrices(instance, model);
    EXPECT_EQ(shared.air, alone.air);
    EXPECT_EQ(shared.ground, alone.ground);
  }
  EXPECT_EQ(travel_matrices(instance, profiles, DistanceModel::geodesic).ground, profiles.of(VehicleKind::ground).matrix());
  EXPECT_EQ(travel_matrices(instance, profiles, DistanceModel::euclidean).ground, straight_line_matrix(instance));
}

// ValidEnclosedTask.json: task 1 sits inside a ring of overlapping discs that block all.
TEST(GeometryProfiles, AnEnclosedTaskIsUnreachableInTheMatrixButNotInStraightLines) {
  const Instance instance = read_scenario(testing::scenario_fixture("ValidEnclosedTask"));
  const GeometryProfiles profiles(instance);
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground}) {
    const DistanceMatrix& m = profiles.of(kind).matrix();
    EXPECT_FALSE(m.reachable(0, 1));
    EXPECT_TRUE(m.reachable(0, 2));
    EXPECT_EQ(m, geometry::ShortestPaths(instance.blocking_discs(kind)).distance_matrix(locations(instance)));
    EXPECT_FALSE(profiles.of(kind).paths().path(instance.location(0), instance.location(1)).has_value());
  }
  EXPECT_TRUE(straight_line_matrix(instance).reachable(0, 1));
  EXPECT_EQ(travel_matrices(instance, profiles, DistanceModel::geodesic).air, profiles.of(VehicleKind::air).matrix());
}

TEST(GeometryProfiles, FixedDistancesAreTheMatrixOfBothKinds) {
  const Instance instance = read_benchmark(testing::benchmark_file("cvrp/E-n13-k4.vrp"), {});
  ASSERT_TRUE(instance.fixed_distances().has_value());
  const GeometryProfiles profiles(instance);
  EXPECT_EQ(profiles.of(VehicleKind::air).matrix(), instance.fixed_distances()->matrix);
  EXPECT_EQ(profiles.of(VehicleKind::ground).matrix(), instance.fixed_distances()->matrix);
}

}  // namespace
}  // namespace rescueplan
