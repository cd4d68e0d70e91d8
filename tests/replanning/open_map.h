#pragma once
// An open map for the replanning tests that need no obstacles: 20 km square, the base at the origin, one
// drone type at 10 m/s with 100 km of range and 10 kg of payload.

#include "formulation/geometry_profiles.h"
#include "formulation/instance.h"
#include "replanning/carried_order.h"

namespace rescueplan::replanning::testing {

// The map, and (leg) a vehicle out at (1000, 0) at 10 m/s.
struct OpenMap {
  Instance instance = [] {
    Instance::Data d;
    d.name = "open";
    d.bounds = {{-10000, -10000}, {10000, 10000}};
    d.base = {0, 0};
    VehicleType uav;
    uav.name = "uav";
    uav.count = 1;
    uav.speed_mps = 10.0;
    uav.range_m = 1e5;
    uav.payload_kg = 10.0;
    d.vehicle_types = {uav};
    return Instance(d);
  }();
  GeometryProfiles profiles{instance};
  const KindGeometry& air() const { return profiles.of(VehicleKind::air); }
  CarriedLeg leg(double range_left_m) const { return {{1000, 0}, 0.0, {0, 0}, 10.0, range_left_m}; }
};

}  // namespace rescueplan::replanning::testing
