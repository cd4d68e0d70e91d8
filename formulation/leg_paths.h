#pragma once
// The paths a vehicle follows between consecutive stops, as the plan builder asks for them. The
// implementations (exact geodesics, OMPL Informed-RRT*) are the paths stage: paths/.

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

}  // namespace rescueplan
