#pragma once
// Internal: shortest paths over the visibility graph from one query point (Dijkstra), and the choice and
// reconstruction of the best route to another query point.
//
// Query points are not inserted into the graph. A source seeds Dijkstra at the graph nodes next to its
// tangent points; a target is reached from the nodes next to its own tangent points. The only routes that
// meet no graph node (a straight segment, or tangent-arc-tangent on one circle between two graph nodes) are
// checked directly. This is the same shortest path as on the graph with both points inserted, but the
// graph is shared by all queries and never copied.

#include <limits>
#include <span>
#include <vector>

#include "core/distance_matrix.h"
#include "geometry/path.h"
#include "geometry/visibility_graph.h"

namespace rescueplan::geometry::detail {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

// Dijkstra distances from a source query point to every graph node. via[n]: the edge index that reached n,
// or -2 - (2 * attachment + 0|1) when seeded from the source's attachment through its arc to the successor
// (0) or predecessor (1); -1 when unreached.
struct SearchTree {
  std::vector<double> distance;
  std::vector<int> via;
};

SearchTree search_from(const VisibilityGraph& graph, const QueryPoint& source);

// The best length reaching `target` from the tree's graph nodes (through a node next to one of its tangent
// points). `best_attachment` and `from_predecessor` say which, when finite.
double through_graph(const QueryPoint& target, const SearchTree& tree, int* best_attachment = nullptr,
                     bool* from_predecessor = nullptr);

// The signed sweep of the arc from attachment a to attachment b along their common circle that passes no
// graph node and stays on the union's boundary, the shorter when two qualify; NaN when there is none.
double circle_link_sweep(const VisibilityGraph& graph, const Attachment& a, const Attachment& b);

struct Route {
  enum class Kind { none, same_point, direct, along_circle, through_graph };
  Kind kind = Kind::none;
  double length = infinity;
  int source_attachment = -1;
  int target_attachment = -1;
  double sweep = 0.0;             // along_circle
  bool from_predecessor = false;  // through_graph
};

Route best_route(const VisibilityGraph& graph, const QueryPoint& source, const QueryPoint& target,
                 const SearchTree& tree);

Path build_path(const VisibilityGraph& graph, const QueryPoint& source, const QueryPoint& target,
                const SearchTree& tree, const Route& route);

// All pairwise geodesic lengths among `points`: every point attached once, one Dijkstra per point filling
// its row to the right, the rest by symmetry (docs/geometry.md, "Matrix"). The rows are shared among
// `threads` threads (0: one per core), which changes no entry.
DistanceMatrix geodesic_matrix(const VisibilityGraph& graph, std::span<const Point> points, std::size_t threads = 0);

}  // namespace rescueplan::geometry::detail
