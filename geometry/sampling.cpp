#include "geometry/sampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rescueplan::geometry {
namespace {

// The polygon is built around R (1 + outward_margin): rounding in cos/sin puts a tangent chord up to a few
// ulps inside R, and the exact clearance test would then reject it. A relative 1e-9 (a micrometre on a
// 1 km disc) is far above rounding and far below any tolerance a planner cares about.
constexpr double outward_margin = 1e-9;
constexpr double smallest_step = 1e-6;  // rad

// The largest half-step x with tan(x) / x - 1 <= tolerance, capped at pi / 8 (bisection: monotone in x).
double max_half_step(double tolerance) {
  double lo = 0.0, hi = std::acos(-1.0) / 8.0;
  if (std::tan(hi) / hi - 1.0 <= tolerance) return hi;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::tan(mid) / mid - 1.0 <= tolerance ? lo : hi) = mid;
  }
  return lo;
}

int steps_for(const Arc& arc, double half_step) {
  return std::max(1, static_cast<int>(std::ceil(std::abs(arc.sweep) / (2.0 * half_step))));
}

struct Sampled {
  Polyline points;
  std::vector<int> owner;  // the arc (index into path.pieces) a point belongs to, or -1
};

Sampled build(const Path& path, const std::vector<int>& steps) {
  Sampled out;
  auto emit = [&](Point p, int owner) {
    if (!out.points.empty() && out.points.back() == p) return;
    out.points.push_back(p);
    out.owner.push_back(owner);
  };
  emit(path.from, -1);
  const std::size_t count = path.pieces.size();
  for (std::size_t i = 0; i < count; ++i) {
    if (const auto* arc = std::get_if<Arc>(&path.pieces[i])) {
      const int n = steps[i];
      const double step = arc->sweep / n;
      // Vertices where consecutive tangent lines (at start + k step) meet: the first and last tangent lines
      // are the incoming and outgoing segments, so the tangent points themselves are not needed.
      const double vertex_radius = arc->radius * (1.0 + outward_margin) / std::cos(step / 2.0);
      for (int k = 0; k < n; ++k) {
        const double angle = arc->start_angle + (k + 0.5) * step;
        emit({arc->center.x + vertex_radius * std::cos(angle), arc->center.y + vertex_radius * std::sin(angle)},
             static_cast<int>(i));
      }
    } else {
      // A segment's end is a tangent point where an arc follows (that arc's first vertex continues the
      // segment's line); otherwise it is a corner of the path and kept.
      const bool arc_follows = i + 1 < count && std::holds_alternative<Arc>(path.pieces[i + 1]);
      if (!arc_follows && i + 1 < count) emit(std::get<Segment>(path.pieces[i]).to, -1);
    }
  }
  emit(path.to, -1);
  return out;
}

std::vector<int> initial_steps(const Path& path, const SamplingOptions& options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw std::invalid_argument("SamplingOptions: " + problem);
  const double half_step = max_half_step(options.max_relative_extra_length);
  std::vector<int> steps(path.pieces.size(), 0);
  for (std::size_t i = 0; i < path.pieces.size(); ++i)
    if (const auto* arc = std::get_if<Arc>(&path.pieces[i])) steps[i] = steps_for(*arc, half_step);
  return steps;
}

}  // namespace

std::string SamplingOptions::validate() const {
  if (!(max_relative_extra_length > 0.0) || !std::isfinite(max_relative_extra_length))
    return "max_relative_extra_length must be finite and > 0";
  return {};
}

Polyline sample(const Path& path, const SamplingOptions& options) { return build(path, initial_steps(path, options)).points; }

Polyline sample(const Path& path, const ObstacleField& field, const SamplingOptions& options) {
  std::vector<int> steps = initial_steps(path, options);
  for (;;) {
    Sampled sampled = build(path, steps);
    std::vector<bool> refine(path.pieces.size(), false);
    for (std::size_t k = 1; k < sampled.points.size(); ++k) {
      if (field.is_clear(sampled.points[k - 1], sampled.points[k])) continue;
      for (int owner : {sampled.owner[k - 1], sampled.owner[k]})
        if (owner >= 0 && std::abs(std::get<Arc>(path.pieces[owner]).sweep) / steps[owner] > 2.0 * smallest_step)
          refine[owner] = true;
    }
    if (std::find(refine.begin(), refine.end(), true) == refine.end()) return std::move(sampled.points);
    for (std::size_t i = 0; i < refine.size(); ++i)
      if (refine[i]) steps[i] *= 2;
  }
}

}  // namespace rescueplan::geometry
