#pragma once
// A collision-free path as the geodesic planner returns it: straight segments and circular arcs.

#include <variant>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::geometry {

struct Segment {
  Point from;
  Point to;
};

// An arc of the circle (center, radius), from start_angle (radians) through a signed sweep:
// positive is counter-clockwise. Its end angle is start_angle + sweep.
struct Arc {
  Point center;
  double radius = 0.0;
  double start_angle = 0.0;
  double sweep = 0.0;
};

using PathPiece = std::variant<Segment, Arc>;

// The pieces run from `from` to `to`, each starting where the previous one ends (up to rounding: arc
// ends are computed from angles). A path between equal points has no pieces.
struct Path {
  Point from;
  Point to;
  std::vector<PathPiece> pieces;
};

inline Point point_at(const Arc& arc, double angle) {
  return {arc.center.x + arc.radius * std::cos(angle), arc.center.y + arc.radius * std::sin(angle)};
}
inline Point start_point(const Arc& arc) { return point_at(arc, arc.start_angle); }
inline Point end_point(const Arc& arc) { return point_at(arc, arc.start_angle + arc.sweep); }

inline double length(const Segment& segment) { return distance(segment.from, segment.to); }
inline double length(const Arc& arc) { return arc.radius * std::abs(arc.sweep); }
double length(const PathPiece& piece);
double length(const Path& path);

// The same path travelled the other way.
Path reversed(const Path& path);

}  // namespace rescueplan::geometry
