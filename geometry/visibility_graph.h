#pragma once
// Internal: the tangent visibility graph among the discs, built once per disc set, and the attachment
// of query points to it. See docs/geometry.md for the method and the conventions.

#include <cstdint>
#include <vector>

#include "geometry/boundary_arcs.h"
#include "geometry/disc_index.h"
#include "geometry/point.h"

namespace rescueplan::geometry::detail {

// A tangent point on circle `disc`.
struct GraphNode {
  int disc = 0;
  double angle = 0.0;
  Point point;
};

// A straight tangent segment, or the arc of the `from` node's circle to `to` through a signed sweep
// (positive: counter-clockwise).
struct GraphEdge {
  int from = 0;
  int to = 0;
  double length = 0.0;
  bool is_arc = false;
  double sweep = 0.0;
};

// Where a query point touches a circle: the query point, a straight tangent segment to `point`, then
// arcs along the circle. `successor` and `predecessor` are the graph nodes met first going counter-
// clockwise and clockwise (slot = successor's position in the circle's node list; -1 when the circle has
// no graph nodes). The arcs to them are +infinity when they leave the union's boundary.
struct Attachment {
  int disc = 0;
  double angle = 0.0;
  Point point;
  double segment_length = 0.0;
  int slot = -1;
  int successor = -1;
  int predecessor = -1;
  double arc_to_successor = 0.0;
  double arc_to_predecessor = 0.0;
};

// A query point with its tangents. `inside` when it is strictly inside a disc (it reaches nothing);
// `on_circle` lists the discs whose circle it lies on (within a relative 1e-9 of the radius).
struct QueryPoint {
  Point point;
  bool inside = false;
  std::vector<int> on_circle;
  std::vector<Attachment> attachments;
};

class VisibilityGraph {
 public:
  explicit VisibilityGraph(const std::vector<Disc>& discs);

  const std::vector<Disc>& discs() const { return index_.discs(); }
  const std::vector<GraphNode>& nodes() const { return nodes_; }
  std::size_t edge_count() const { return edges_.size(); }
  // The edges leaving `node`.
  const GraphEdge* edges_begin(int node) const { return edges_.data() + edge_start_[node]; }
  const GraphEdge* edges_end(int node) const { return edges_.data() + edge_start_[node + 1]; }
  // Node ids of circle `disc` sorted by angle.
  const std::vector<int>& circle_nodes(int disc) const { return circle_nodes_[disc]; }
  const BoundaryArcs& boundary(int disc) const { return boundary_[disc]; }

  QueryPoint attach(Point p) const;
  // The straight segment between two query points cuts no disc.
  bool sees(const QueryPoint& a, const QueryPoint& b) const;
  // The arc of `disc` from angle `start` through signed `sweep` lies on the union's boundary.
  bool arc_is_free(int disc, double start, double sweep) const;

 private:
  // The segment [a, b] cuts no disc interior, ignoring discs `skip_1` and `skip_2` (those the segment is
  // tangent to), and deciding the discs whose circle an end lies on by the direction it leaves in.
  bool segment_clear(Point a, Point b, int skip_1, int skip_2, const std::vector<int>* a_on_circle,
                     const std::vector<int>* b_on_circle) const;

  DiscIndex index_;                       // distinct discs whose circle has some free boundary
  std::vector<BoundaryArcs> boundary_;
  DiscIndex all_discs_;                   // every distinct disc, for "is this point inside" tests
  std::vector<GraphNode> nodes_;
  std::vector<GraphEdge> edges_;          // grouped by `from`
  std::vector<std::uint32_t> edge_start_;
  std::vector<std::vector<int>> circle_nodes_;
};

}  // namespace rescueplan::geometry::detail
