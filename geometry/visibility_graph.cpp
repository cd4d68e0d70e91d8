#include "geometry/visibility_graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "geometry/exact_predicates.h"
#include "geometry/tangents.h"

namespace rescueplan::geometry::detail {
namespace {

// A query point within this relative distance of a circle is taken to lie on it (see docs/geometry.md).
constexpr double on_circle_tolerance = 1e-9;

bool near_circle(Point p, const Disc& disc) {
  return std::abs(distance(p, disc.center) - disc.radius) <= on_circle_tolerance * disc.radius;
}

// Distinct discs with a non-empty interior, in a fixed order. Coincident copies would cover each other
// entirely; radius-0 discs block nothing.
std::vector<Disc> distinct_discs(const std::vector<Disc>& discs) {
  std::vector<Disc> result;
  for (const Disc& d : discs)
    if (d.radius > 0.0) result.push_back(d);
  auto key = [](const Disc& d) { return std::tuple(d.center.x, d.center.y, d.radius); };
  std::sort(result.begin(), result.end(), [&](const Disc& a, const Disc& b) { return key(a) < key(b); });
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

// The discs whose circle keeps some part on the union's boundary. A disc inside the union of the others
// never decides whether a segment is clear (the others block whatever it blocks), so dropping it changes
// no answer and leaves the graph free of nodes that no path could use.
std::vector<Disc> discs_with_boundary(const DiscIndex& all) {
  const auto arcs = BoundaryArcs::of_all(all);
  std::vector<Disc> kept;
  for (std::size_t i = 0; i < arcs.size(); ++i)
    if (!arcs[i].fully_covered()) kept.push_back(all.discs()[i]);
  return kept;
}

bool contains(const std::vector<int>* list, int value) {
  return list != nullptr && std::find(list->begin(), list->end(), value) != list->end();
}

}  // namespace

VisibilityGraph::VisibilityGraph(const std::vector<Disc>& input)
    : all_discs_(distinct_discs(input)) {
  index_ = DiscIndex(discs_with_boundary(all_discs_));
  boundary_ = BoundaryArcs::of_all(index_);
  const auto& discs = index_.discs();
  const int n = static_cast<int>(discs.size());
  circle_nodes_.assign(n, {});

  auto add_node = [&](int disc, const TangentPoint& t) {
    nodes_.push_back({disc, t.angle, t.point});
    circle_nodes_[disc].push_back(static_cast<int>(nodes_.size()) - 1);
    return static_cast<int>(nodes_.size()) - 1;
  };
  auto add_segment = [&](int u, int v) {
    const double len = distance(nodes_[u].point, nodes_[v].point);
    edges_.push_back({u, v, len, false, 0.0});
    edges_.push_back({v, u, len, false, 0.0});
  };

  // Tangent segments: the outer and inner bitangents of every pair, kept when they cut no disc.
  std::array<Bitangent, 4> candidates;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const auto contact = exact::classify_pair(discs[i], discs[j]);
      const int count = bitangents(discs[i], discs[j], contact == exact::PairContact::separate, candidates);
      for (int k = 0; k < count; ++k) {
        const Bitangent& t = candidates[k];
        if (!boundary_[i].is_free(t.on_first.angle) || !boundary_[j].is_free(t.on_second.angle)) continue;
        if (!segment_clear(t.on_first.point, t.on_second.point, i, j, nullptr, nullptr)) continue;
        add_segment(add_node(i, t.on_first), add_node(j, t.on_second));
      }
      if (contact == exact::PairContact::externally_tangent) {
        // Both inner bitangents collapse into the contact point: a zero-length link lets a path pass the
        // pinch from one circle to the other.
        const double toward = angle_of(discs[j].center - discs[i].center);
        const double back = angle_of(discs[i].center - discs[j].center);
        if (boundary_[i].is_free(toward) && boundary_[j].is_free(back)) {
          const int u = add_node(i, {point_on(discs[i], toward), toward});
          const int v = add_node(j, {point_on(discs[j], back), back});
          edges_.push_back({u, v, 0.0, false, 0.0});
          edges_.push_back({v, u, 0.0, false, 0.0});
        }
      }
    }
  }

  // Arcs between angularly consecutive tangent points, kept when the arc stays on the union's boundary.
  for (int i = 0; i < n; ++i) {
    auto& ids = circle_nodes_[i];
    std::sort(ids.begin(), ids.end(), [&](int a, int b) { return nodes_[a].angle < nodes_[b].angle; });
    const std::size_t k = ids.size();
    if (k < 2) continue;
    for (std::size_t m = 0; m < k; ++m) {
      const int u = ids[m], v = ids[(m + 1) % k];
      const double sweep = m + 1 < k ? nodes_[v].angle - nodes_[u].angle : nodes_[v].angle + two_pi - nodes_[u].angle;
      if (!boundary_[i].is_free(nodes_[u].angle, sweep)) continue;
      const double len = discs[i].radius * sweep;
      edges_.push_back({u, v, len, true, sweep});
      edges_.push_back({v, u, len, true, -sweep});
    }
  }

  std::stable_sort(edges_.begin(), edges_.end(), [](const GraphEdge& a, const GraphEdge& b) { return a.from < b.from; });
  edge_start_.assign(nodes_.size() + 1, 0);
  for (const GraphEdge& e : edges_) ++edge_start_[e.from + 1];
  for (std::size_t k = 1; k < edge_start_.size(); ++k) edge_start_[k] += edge_start_[k - 1];
}

bool VisibilityGraph::segment_clear(Point a, Point b, int skip_1, int skip_2, const std::vector<int>* a_on_circle,
                                    const std::vector<int>* b_on_circle) const {
  const auto& discs = index_.discs();
  const bool blocked = index_.any_along(a, b, [&](int k) {
    if (k == skip_1 || k == skip_2) return false;  // the segment is tangent to it: touching is clear
    const bool at_a = contains(a_on_circle, k), at_b = contains(b_on_circle, k);
    if (at_a || at_b)  // an end on this circle: a disc is convex, so only the leaving direction matters
      return (at_a && exact::heads_inward(a, b, discs[k].center)) || (at_b && exact::heads_inward(b, a, discs[k].center));
    return exact::segment_enters(a, b, discs[k]);
  });
  return !blocked;
}

bool VisibilityGraph::arc_is_free(int disc, double start, double sweep) const {
  return sweep >= 0.0 ? boundary_[disc].is_free(start, sweep) : boundary_[disc].is_free(start + sweep, -sweep);
}

QueryPoint VisibilityGraph::attach(Point p) const {
  QueryPoint q;
  q.point = p;
  const auto& all = all_discs_.discs();
  q.inside = all_discs_.any_along(p, p, [&](int k) { return exact::point_in_interior(p, all[k]) && !near_circle(p, all[k]); });
  if (q.inside) return q;

  const auto& discs = index_.discs();
  index_.any_along(p, p, [&](int k) {
    if (near_circle(p, discs[k]) && !contains(&q.on_circle, k)) q.on_circle.push_back(k);
    return false;
  });

  auto add = [&](int disc, Point point, double angle, double segment_length) {
    Attachment a{disc, angle, point, segment_length};
    const auto& ids = circle_nodes_[disc];
    if (!ids.empty()) {
      auto it = std::lower_bound(ids.begin(), ids.end(), angle, [&](int id, double value) { return nodes_[id].angle < value; });
      const std::size_t s = it == ids.end() ? 0 : static_cast<std::size_t>(it - ids.begin());
      const std::size_t pred = (s + ids.size() - 1) % ids.size();
      a.slot = static_cast<int>(s);
      a.successor = ids[s];
      a.predecessor = ids[pred];
      const double forward = ccw_angle(angle, nodes_[a.successor].angle);
      const double backward = ccw_angle(nodes_[a.predecessor].angle, angle);
      const double r = discs[disc].radius;
      constexpr double unreachable = std::numeric_limits<double>::infinity();
      a.arc_to_successor = boundary_[disc].is_free(angle, forward) ? r * forward : unreachable;
      a.arc_to_predecessor = boundary_[disc].is_free(nodes_[a.predecessor].angle, backward) ? r * backward : unreachable;
    }
    q.attachments.push_back(a);
  };

  for (int k : q.on_circle) {
    const double angle = angle_of(p - discs[k].center);
    if (boundary_[k].is_free(angle)) add(k, p, angle, 0.0);
  }
  for (int k = 0; k < static_cast<int>(discs.size()); ++k) {
    if (contains(&q.on_circle, k)) continue;
    for (const TangentPoint& t : tangents_from_point(p, discs[k])) {
      if (!boundary_[k].is_free(t.angle)) continue;
      if (!segment_clear(p, t.point, k, -1, &q.on_circle, nullptr)) continue;
      add(k, t.point, t.angle, distance(p, t.point));
    }
  }
  return q;
}

bool VisibilityGraph::sees(const QueryPoint& a, const QueryPoint& b) const {
  if (a.inside || b.inside) return false;
  return segment_clear(a.point, b.point, -1, -1, &a.on_circle, &b.on_circle);
}

}  // namespace rescueplan::geometry::detail
