#include "smoothing/turn_loops.h"

#include <algorithm>
#include <cmath>

namespace rescueplan::smoothing::detail {
namespace {

using geometry::Point;

constexpr double kSqrt3 = 1.7320508075688772;
constexpr double kMaxStepRad = 10.0 * M_PI / 180.0;  // inscribed chords keep R cos(5 deg) > R / (1 + slack)

double turn_angle(Point a, Point b, Point c) {
  const Point u = b - a, v = c - b;
  return std::atan2(std::abs(geometry::cross(u, v)), geometry::dot(u, v));
}

Point unit(Point v) { return (1.0 / geometry::norm(v)) * v; }

// Points of an arc of `radius` about `center` (local frame) from angle `from` to `to`, excluding `from`.
void arc(std::vector<Point>& out, Point center, double radius, double from, double to, double spacing) {
  const double sweep = std::abs(to - from);
  const int steps = std::max({2, static_cast<int>(std::ceil(sweep / kMaxStepRad)),
                              static_cast<int>(std::ceil(sweep * radius / spacing))});
  for (int s = 1; s <= steps; ++s) {
    const double phi = from + (to - from) * s / steps;
    out.push_back(center + radius * Point{std::cos(phi), std::sin(phi)});
  }
}

}  // namespace

// The teardrop ("light bulb") turn: from S heading a, turn right 60 degrees on a circle of radius R, left
// 300 degrees on a second, right 60 degrees on a third, and arrive back at S heading -a. Every piece has
// radius R and the joins are tangent, so the loop is drivable with R; its tip, (1 + sqrt 3) R beyond S on
// the axis, is put on the task. The axis a bisects the incoming direction and the reversed outgoing one.
void seed_turn_loops(WaypointProblem& problem, const SmoothingInput&, const SmoothingOptions& options) {
  const double radius = problem.curvature_radius;
  if (radius <= 0.0) return;
  const std::vector<Point>& w = problem.reference;
  const double reach = (1.0 + kSqrt3) * radius;  // from S to the tip
  const double threshold = options.loop_turn_threshold_deg * M_PI / 180.0;

  std::vector<Point> out;
  std::vector<char> fixed;
  std::vector<std::size_t> positions;
  std::size_t copied = 0;  // w[0, copied) is already in `out`
  // A free point on top of the previous one would give a zero-length segment (atan2(0, 0) in a turn): skip it.
  auto push = [&](Point q, char is_fixed) {
    if (!is_fixed && !out.empty() && geometry::distance(out.back(), q) < 1e-9) return;
    out.push_back(q);
    fixed.push_back(is_fixed);
  };
  const std::size_t count = problem.fixed_positions.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t p = problem.fixed_positions[k];
    bool seeded = false;
    if (k > 0 && k + 1 < count && turn_angle(w[p - 1], w[p], w[p + 1]) > threshold) {
      // Cut back along the incoming leg and forward along the outgoing one by `reach` of arc length.
      std::size_t in = p, after = p;
      double walked = 0.0;
      while (in > problem.fixed_positions[k - 1] && walked < reach) walked += geometry::distance(w[in - 1], w[in]), --in;
      const bool in_ok = walked >= reach && in >= copied;
      walked = 0.0;
      while (after < problem.fixed_positions[k + 1] && walked < reach) walked += geometry::distance(w[after], w[after + 1]), ++after;
      if (in_ok && walked >= reach && in > problem.fixed_positions[k - 1] && after < problem.fixed_positions[k + 1]) {
        const Point t = w[p];
        const Point a = unit(unit(w[p] - w[p - 1]) - unit(w[p + 1] - w[p]));
        const Point n{-a.y, a.x};
        auto place = [&](Point local) { return t + (local.x - reach) * a + local.y * n; };
        std::vector<Point> first, second;  // local frame: S at the origin, x along a, y along n
        first.push_back({0.0, 0.0});
        arc(first, {0.0, -radius}, radius, M_PI / 2.0, M_PI / 6.0, options.spacing_m);
        arc(first, {kSqrt3 * radius, 0.0}, radius, 7.0 * M_PI / 6.0, 2.0 * M_PI, options.spacing_m);
        first.pop_back();  // the tip is the task itself
        arc(second, {kSqrt3 * radius, 0.0}, radius, 2.0 * M_PI, 17.0 * M_PI / 6.0, options.spacing_m);
        arc(second, {0.0, radius}, radius, -M_PI / 6.0, -M_PI / 2.0, options.spacing_m);
        for (std::size_t i = copied; i <= in; ++i) push(w[i], problem.fixed[i]);
        for (const Point& q : first) push(place(q), 0);
        positions.push_back(out.size());
        push(t, 1);
        for (const Point& q : second) push(place(q), 0);
        copied = after;
        problem.loop_seeded[k - 1] = 1;
        problem.loop_seeded[k] = 1;
        seeded = true;
      }
    }
    if (!seeded) {
      for (std::size_t i = copied; i <= p; ++i) push(w[i], problem.fixed[i]);
      positions.push_back(out.size() - 1);
      copied = p + 1;
    }
  }
  problem.reference = std::move(out);
  problem.fixed = std::move(fixed);
  problem.fixed_positions = std::move(positions);
}

}  // namespace rescueplan::smoothing::detail
