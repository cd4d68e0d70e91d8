#pragma once
// Turning a geodesic (segments and arcs) into the polyline that plan files carry. Every arc becomes a
// circumscribed polygon: its edges are tangent to a circle slightly larger than the arc's, so no chord
// comes closer to the centre than the radius, and the polyline keeps the clearance the arc kept.

#include <string>

#include "geometry/obstacle_field.h"
#include "geometry/path.h"
#include "geometry/polyline.h"

namespace rescueplan::geometry {

struct SamplingOptions {
  // Per arc: (polygon length - arc length) / arc length stays at or below this. The polygon over an arc
  // of n steps of angle d has length R n 2 tan(d/2) against R n d.
  double max_relative_extra_length = 1e-3;

  // Empty when valid; otherwise why not.
  std::string validate() const;
};

// The polyline from exactly path.from to exactly path.to. Throws std::invalid_argument for invalid options.
Polyline sample(const Path& path, const SamplingOptions& options = {});

// The same, then checked with field.is_clear on every segment: an arc whose polygon still cuts a nearby
// disc (a polygon corner sticks out by up to R (1 / cos(d/2) - 1)) is subdivided further, halving its step
// until every segment is clear or the step is below 1e-6 rad. The result is clear whenever the path
// keeps a positive gap to every disc it does not touch.
Polyline sample(const Path& path, const ObstacleField& field, const SamplingOptions& options = {});

}  // namespace rescueplan::geometry
