// Legs over profiles built once (the pipeline's way) are the legs each builder made from its own graphs.
#include <gtest/gtest.h>

#include "formulation/geometry_profiles.h"
#include "formulation/load_instance.h"
#include "paths/geodesic_legs.h"
#include "paths/rrt_legs.h"

namespace rescueplan::paths {
namespace {

TEST(SharedProfiles, GeodesicLegsAreTheSelfBuiltOnes) {
  const Instance instance = load_instance("data/scenarios/paper-15.json");
  const GeometryProfiles profiles(instance);
  const auto shared = geodesic_legs(instance, profiles);
  const auto alone = geodesic_legs(instance);
  std::size_t detours = 0;
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground})
    for (std::size_t i = 0; i <= instance.num_tasks(); ++i)
      for (std::size_t j = 0; j <= instance.num_tasks(); ++j) {
        const geometry::Polyline leg = shared->leg(kind, i, j);
        EXPECT_EQ(leg, alone->leg(kind, i, j)) << rescueplan::to_string(kind) << " " << i << "->" << j;
        if (leg.size() > 2) ++detours;
      }
  EXPECT_GT(detours, 0u);  // the scenario's obstacles really bend some legs
}

TEST(SharedProfiles, RrtLegsAreTheSelfBuiltOnes) {
  const Instance instance = load_instance("data/scenarios/paper-15.json");
  const GeometryProfiles profiles(instance);
  RrtOptions options;
  options.iterations = 300;
  options.seed = 3;
  const RrtLegs shared(instance, profiles, options), alone(instance, options);
  std::size_t planned = 0;
  for (VehicleKind kind : {VehicleKind::air, VehicleKind::ground})
    for (std::size_t i = 0; i <= instance.num_tasks(); ++i)
      for (std::size_t j = i + 1; j <= instance.num_tasks(); ++j) {
        const RrtLeg a = shared.plan(kind, i, j), b = alone.plan(kind, i, j);
        EXPECT_EQ(a.path, b.path) << rescueplan::to_string(kind) << " " << i << "->" << j;
        EXPECT_EQ(a.report.status, b.report.status);
        EXPECT_EQ(a.report.geodesic_length_m, b.report.geodesic_length_m);
        if (a.report.status == LegStatus::solved) ++planned;
      }
  EXPECT_GT(planned, 0u);  // some legs go through the planner, not only straight ones
}

}  // namespace
}  // namespace rescueplan::paths
