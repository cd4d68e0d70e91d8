#pragma once
// The discrete turning-radius measure of a polyline, shared by the smoother and the validator
// (docs/validation.md). A polyline is drivable with turning radius R when every vertex of turning angle
// theta can be replaced by a circular fillet of radius R, which takes R tan(theta / 2) of each adjacent
// segment: for every segment the two ends' needs fit in its length. A circumscribed polygon of a circle
// of radius R meets this exactly, so geodesic arcs written as docs/formats.md says pass for their own radius.

#include <span>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::geometry {

// Per segment (from point i to i + 1) the largest fillet radius its two end turns admit (+infinity where
// neither end turns): length / (tan(theta_a / 2) + tan(theta_b / 2)), turning angles by atan2. The first
// and last points do not turn; repeated points are skipped, and a segment of zero length gets the radius of
// the segment it repeats.
std::vector<double> admissible_radii(std::span<const Point> path);

// The smallest of admissible_radii (+infinity for a straight path).
double min_admissible_radius(std::span<const Point> path);

// The same measure as a curvature profile, for plotting a path against its vehicle's limit: one piece per
// segment of nonzero length, spanning its distances along the path, with curvature 1 / admissible radius
// (0 on straight stretches; very large where the path doubles back). The measure belongs to the whole
// segment, so a plot should draw it as a step, not as a point.
struct CurvatureSample {
  double from_m = 0.0;  // distance along the path where the segment starts
  double to_m = 0.0;    // and where it ends
  double curvature_per_m = 0.0;
};
std::vector<CurvatureSample> curvature_profile(std::span<const Point> path);

}  // namespace rescueplan::geometry
