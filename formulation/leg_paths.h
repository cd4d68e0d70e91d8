#pragma once
// The paths a vehicle follows between consecutive stops: exact geodesics per vehicle kind, written as
// clearance-safe polylines (geometry's circumscribed-polygon sampling). Built once per instance.

#include <memory>

#include "formulation/instance.h"
#include "geometry/polyline.h"

namespace rescueplan {

class LegPaths {
 public:
  virtual ~LegPaths() = default;
  // The polyline from location `from` to location `to` (0 the base, 1..n tasks), both ends included exactly.
  // Throws std::runtime_error when the pair is unreachable for this kind.
  virtual geometry::Polyline leg(VehicleKind kind, std::size_t from, std::size_t to) const = 0;
};

// Geodesic legs; straight lines for instances with fixed distances (benchmark files, no obstacles).
std::unique_ptr<LegPaths> geodesic_legs(const Instance& instance);

}  // namespace rescueplan
