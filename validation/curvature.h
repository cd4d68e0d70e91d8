#pragma once
// The discrete turning-radius measure of a polyline (docs/validation.md). A polyline is drivable with
// turning radius R when every vertex of turning angle theta can be replaced by a circular fillet of radius R,
// which takes R * tan(theta / 2) of each adjacent segment: for every segment, the two ends' needs fit in its
// length. A circumscribed polygon of a circle of radius R meets this exactly, so geodesic arcs written as
// FORMATS.md says pass for R up to their circle's radius.

#include <span>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::validation {

struct TightSegment {
  std::size_t segment = 0;   // from point `segment` to `segment + 1`
  double radius_m = 0.0;     // the largest fillet radius this segment admits
};

// Per segment, the largest radius its two end fillets admit (+infinity where neither end turns). The first
// and last points do not turn. Collinear runs are merged first, so a vertex inside a straight line needs
// nothing.
std::vector<TightSegment> admissible_radii(std::span<const geometry::Point> path);

}  // namespace rescueplan::validation
