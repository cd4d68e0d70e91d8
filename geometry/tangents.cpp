#include "geometry/tangents.h"

#include <algorithm>
#include <cmath>

namespace rescueplan::geometry::detail {

double angle_of(Point v) {
  const double a = std::atan2(v.y, v.x);
  return a < 0.0 ? a + two_pi : a;
}

double ccw_angle(double from, double to) {
  double d = std::fmod(to - from, two_pi);
  if (d < 0.0) d += two_pi;
  return d >= two_pi ? 0.0 : d;
}

Point point_on(const Disc& disc, double angle) {
  return {disc.center.x + disc.radius * std::cos(angle), disc.center.y + disc.radius * std::sin(angle)};
}

namespace {
TangentPoint tangent_point(const Disc& disc, double angle) {
  double a = std::fmod(angle, two_pi);
  if (a < 0.0) a += two_pi;
  return {point_on(disc, a), a};
}
}  // namespace

std::array<TangentPoint, 2> tangents_from_point(Point p, const Disc& disc) {
  const Point v = p - disc.center;
  const double d = norm(v);
  const double toward = std::atan2(v.y, v.x);
  // The tangent point, the centre and p form a right angle at the tangent point.
  const double half_opening = std::acos(std::clamp(disc.radius / d, -1.0, 1.0));
  return {tangent_point(disc, toward + half_opening), tangent_point(disc, toward - half_opening)};
}

int bitangents(const Disc& first, const Disc& second, bool with_inner, std::array<Bitangent, 4>& out) {
  const Point v = second.center - first.center;
  const double d = norm(v);
  const double toward = std::atan2(v.y, v.x);
  int count = 0;
  // Outer: both circles on the same side; the common normal n makes angle acos((r1 - r2) / d) with v.
  if (d > std::abs(first.radius - second.radius)) {
    const double opening = std::acos(std::clamp((first.radius - second.radius) / d, -1.0, 1.0));
    for (double side : {1.0, -1.0}) {
      const double normal = toward + side * opening;
      out[count++] = {tangent_point(first, normal), tangent_point(second, normal)};
    }
  }
  // Inner: the line separates the circles; normal angle acos((r1 + r2) / d), opposite on the second.
  if (with_inner && d > first.radius + second.radius) {
    const double opening = std::acos(std::clamp((first.radius + second.radius) / d, -1.0, 1.0));
    for (double side : {1.0, -1.0}) {
      const double normal = toward + side * opening;
      out[count++] = {tangent_point(first, normal), tangent_point(second, normal + two_pi / 2.0)};
    }
  }
  return count;
}

}  // namespace rescueplan::geometry::detail
