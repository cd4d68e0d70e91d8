#pragma once
// Internal: tangent constructions (floating point). The tangent points lie on their circles up to
// rounding; blocking tests never reject a tangent for touching the discs it belongs to (see
// visibility_graph.cpp).

#include <array>

#include "geometry/point.h"

namespace rescueplan::geometry::detail {

inline constexpr double two_pi = 6.283185307179586476925286766559;

// The angle of direction v in [0, 2 pi).
double angle_of(Point v);
// The counter-clockwise angle from `from` to `to`, in [0, 2 pi).
double ccw_angle(double from, double to);
Point point_on(const Disc& disc, double angle);

// A tangent point on a circle, as a point and its polar angle about the centre.
struct TangentPoint {
  Point point;
  double angle = 0.0;
};

// The two points where tangents from p (strictly outside the disc) touch its circle.
std::array<TangentPoint, 2> tangents_from_point(Point p, const Disc& disc);

// A common tangent: touches `first` at on_first and `second` at on_second.
struct Bitangent {
  TangentPoint on_first;
  TangentPoint on_second;
};

// Up to four common tangents: the two outer ones when neither circle lies inside the other
// (distance > |r1 - r2|), and the two inner ones when the discs are disjoint (distance > r1 + r2).
// Returns the number written into `out`.
int bitangents(const Disc& first, const Disc& second, bool with_inner, std::array<Bitangent, 4>& out);

}  // namespace rescueplan::geometry::detail
