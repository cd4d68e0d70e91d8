#include "geometry/shortest_paths.h"

#include "geometry/geodesic_search.h"
#include "geometry/visibility_graph.h"

namespace rescueplan::geometry {

ShortestPaths::ShortestPaths(std::vector<Disc> blocking_discs)
    : graph_(std::make_shared<const detail::VisibilityGraph>(blocking_discs)), field_(std::move(blocking_discs)) {}

std::optional<Path> ShortestPaths::path(Point from, Point to) const {
  const detail::QueryPoint source = graph_->attach(from);
  const detail::QueryPoint target = graph_->attach(to);
  if (source.inside || target.inside) return std::nullopt;
  const detail::SearchTree tree = detail::search_from(*graph_, source);
  const detail::Route route = detail::best_route(*graph_, source, target, tree);
  if (route.kind == detail::Route::Kind::none || !is_reachable(route.length)) return std::nullopt;
  return detail::build_path(*graph_, source, target, tree, route);
}

std::optional<double> ShortestPaths::distance(Point from, Point to) const {
  const detail::QueryPoint source = graph_->attach(from);
  const detail::QueryPoint target = graph_->attach(to);
  if (source.inside || target.inside) return std::nullopt;
  const detail::SearchTree tree = detail::search_from(*graph_, source);
  const detail::Route route = detail::best_route(*graph_, source, target, tree);
  if (!is_reachable(route.length)) return std::nullopt;
  return route.length;
}

DistanceMatrix ShortestPaths::distance_matrix(std::span<const Point> points, std::size_t threads) const {
  return detail::geodesic_matrix(*graph_, points, threads);
}

GraphStatistics ShortestPaths::statistics() const {
  return {graph_->discs().size(), graph_->nodes().size(), graph_->edge_count()};
}

}  // namespace rescueplan::geometry
