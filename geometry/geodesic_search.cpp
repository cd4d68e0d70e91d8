#include "geometry/geodesic_search.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include "geometry/tangents.h"

namespace rescueplan::geometry::detail {

SearchTree search_from(const VisibilityGraph& graph, const QueryPoint& source) {
  const std::size_t n = graph.nodes().size();
  SearchTree tree{std::vector<double>(n, infinity), std::vector<int>(n, -1)};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  auto relax = [&](int node, double d, int via) {
    if (d < tree.distance[node]) {
      tree.distance[node] = d;
      tree.via[node] = via;
      queue.emplace(d, node);
    }
  };
  for (std::size_t k = 0; k < source.attachments.size(); ++k) {
    const Attachment& a = source.attachments[k];
    if (a.successor < 0) continue;
    relax(a.successor, a.segment_length + a.arc_to_successor, -2 - 2 * static_cast<int>(k));
    relax(a.predecessor, a.segment_length + a.arc_to_predecessor, -3 - 2 * static_cast<int>(k));
  }
  const GraphEdge* const first_edge = graph.edges_begin(0);
  while (!queue.empty()) {
    const auto [d, node] = queue.top();
    queue.pop();
    if (d > tree.distance[node]) continue;  // a stale entry
    for (const GraphEdge* e = graph.edges_begin(node); e != graph.edges_end(node); ++e)
      relax(e->to, d + e->length, static_cast<int>(e - first_edge));
  }
  return tree;
}

double through_graph(const QueryPoint& target, const SearchTree& tree, int* best_attachment, bool* from_predecessor) {
  double best = infinity;
  for (std::size_t k = 0; k < target.attachments.size(); ++k) {
    const Attachment& b = target.attachments[k];
    if (b.successor < 0) continue;
    // Arriving at the predecessor node, the arc to b runs counter-clockwise; from the successor, clockwise.
    const double via_predecessor = tree.distance[b.predecessor] + b.arc_to_predecessor + b.segment_length;
    const double via_successor = tree.distance[b.successor] + b.arc_to_successor + b.segment_length;
    if (via_predecessor < best) {
      best = via_predecessor;
      if (best_attachment) *best_attachment = static_cast<int>(k);
      if (from_predecessor) *from_predecessor = true;
    }
    if (via_successor < best) {
      best = via_successor;
      if (best_attachment) *best_attachment = static_cast<int>(k);
      if (from_predecessor) *from_predecessor = false;
    }
  }
  return best;
}

double circle_link_sweep(const VisibilityGraph& graph, const Attachment& a, const Attachment& b) {
  const double none = std::nan("");
  if (a.disc != b.disc || a.slot != b.slot) return none;
  if (a.slot < 0) {  // no graph node on this circle: either way round
    const double ccw = ccw_angle(a.angle, b.angle), cw = -ccw_angle(b.angle, a.angle);
    const bool ccw_free = graph.arc_is_free(a.disc, a.angle, ccw), cw_free = graph.arc_is_free(a.disc, a.angle, cw);
    if (ccw_free && (!cw_free || ccw <= -cw)) return ccw;
    return cw_free ? cw : none;
  }
  // Same slot between two graph nodes: the arc between them that stays inside the slot.
  const double base = graph.nodes()[a.predecessor].angle;
  const double sweep = ccw_angle(base, b.angle) - ccw_angle(base, a.angle);
  return graph.arc_is_free(a.disc, a.angle, sweep) ? sweep : none;
}

Route best_route(const VisibilityGraph& graph, const QueryPoint& source, const QueryPoint& target,
                 const SearchTree& tree) {
  Route route;
  if (source.inside || target.inside) return route;
  if (source.point == target.point) {
    route.kind = Route::Kind::same_point;
    route.length = 0.0;
    return route;
  }
  if (graph.sees(source, target)) {
    route.kind = Route::Kind::direct;
    route.length = distance(source.point, target.point);
    return route;  // a straight segment is never beaten
  }
  int attachment = -1;
  bool from_predecessor = false;
  const double via_graph = through_graph(target, tree, &attachment, &from_predecessor);
  if (via_graph < route.length) route = {Route::Kind::through_graph, via_graph, -1, attachment, 0.0, from_predecessor};
  for (std::size_t i = 0; i < source.attachments.size(); ++i) {
    const Attachment& a = source.attachments[i];
    for (std::size_t j = 0; j < target.attachments.size(); ++j) {
      const Attachment& b = target.attachments[j];
      const double sweep = circle_link_sweep(graph, a, b);
      if (std::isnan(sweep)) continue;
      const double len = a.segment_length + graph.discs()[a.disc].radius * std::abs(sweep) + b.segment_length;
      if (len < route.length)
        route = {Route::Kind::along_circle, len, static_cast<int>(i), static_cast<int>(j), sweep, false};
    }
  }
  return route;
}

namespace {

// Collects pieces, dropping empty ones and merging consecutive arcs that continue each other.
class PathBuilder {
 public:
  explicit PathBuilder(Path& path) : path_(path) {}
  void segment(Point from, Point to) {
    if (!(from == to)) path_.pieces.emplace_back(Segment{from, to});
  }
  void arc(const Disc& disc, double start, double sweep) {
    if (sweep == 0.0) return;
    if (!path_.pieces.empty()) {
      if (auto* last = std::get_if<Arc>(&path_.pieces.back());
          last != nullptr && last->center == disc.center && last->radius == disc.radius &&
          (last->sweep > 0.0) == (sweep > 0.0)) {
        last->sweep += sweep;
        return;
      }
    }
    path_.pieces.emplace_back(Arc{disc.center, disc.radius, start, sweep});
  }

 private:
  Path& path_;
};

}  // namespace

Path build_path(const VisibilityGraph& graph, const QueryPoint& source, const QueryPoint& target,
                const SearchTree& tree, const Route& route) {
  Path path{source.point, target.point, {}};
  PathBuilder out(path);
  const auto& discs = graph.discs();
  const auto& nodes = graph.nodes();
  switch (route.kind) {
    case Route::Kind::none:
    case Route::Kind::same_point: break;
    case Route::Kind::direct: out.segment(source.point, target.point); break;
    case Route::Kind::along_circle: {
      const Attachment& a = source.attachments[route.source_attachment];
      const Attachment& b = target.attachments[route.target_attachment];
      out.segment(source.point, a.point);
      out.arc(discs[a.disc], a.angle, route.sweep);
      out.segment(b.point, target.point);
      break;
    }
    case Route::Kind::through_graph: {
      const Attachment& b = target.attachments[route.target_attachment];
      const int last = route.from_predecessor ? b.predecessor : b.successor;
      // Walk back to the seed, then emit forward.
      std::vector<int> edge_ids;
      int node = last;
      while (tree.via[node] >= 0) {
        edge_ids.push_back(tree.via[node]);
        node = graph.edges_begin(0)[tree.via[node]].from;
      }
      const int seed = -2 - tree.via[node];
      const Attachment& a = source.attachments[seed / 2];
      const bool to_successor = seed % 2 == 0;
      out.segment(source.point, a.point);
      const double first_sweep = to_successor ? ccw_angle(a.angle, nodes[node].angle)
                                              : -ccw_angle(nodes[node].angle, a.angle);
      out.arc(discs[a.disc], a.angle, first_sweep);
      for (auto it = edge_ids.rbegin(); it != edge_ids.rend(); ++it) {
        const GraphEdge& e = graph.edges_begin(0)[*it];
        const GraphNode& u = nodes[e.from];
        const GraphNode& v = nodes[e.to];
        if (e.is_arc)
          out.arc(discs[u.disc], u.angle, e.sweep);
        else
          out.segment(u.point, v.point);
      }
      const double last_sweep = route.from_predecessor ? ccw_angle(nodes[last].angle, b.angle)
                                                       : -ccw_angle(b.angle, nodes[last].angle);
      out.arc(discs[b.disc], nodes[last].angle, last_sweep);
      out.segment(b.point, target.point);
      break;
    }
  }
  return path;
}

}  // namespace rescueplan::geometry::detail
