#pragma once
// Plain planar types that every module speaks. No CGAL here: CGAL stays inside geometry sources.

#include <cmath>

namespace rescueplan::geometry {

// A point or vector in the plane, in metres.
struct Point {
  double x = 0.0;
  double y = 0.0;

  friend bool operator==(const Point&, const Point&) = default;
};

inline Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
inline Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double norm(Point a) { return std::hypot(a.x, a.y); }
inline double distance(Point a, Point b) { return norm(a - b); }

// A closed disc: an obstacle already inflated by the safety distance, or a raw one.
struct Disc {
  Point center;
  double radius = 0.0;

  friend bool operator==(const Disc&, const Disc&) = default;
};

// An axis-aligned rectangle [min.x, max.x] x [min.y, max.y].
struct Box {
  Point min;
  Point max;

  bool contains(Point p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  friend bool operator==(const Box&, const Box&) = default;
};

}  // namespace rescueplan::geometry
