#include "geometry/distance_matrix.h"

#include <stdexcept>
#include <unordered_map>

#include "geometry/geodesic_search.h"
#include "geometry/visibility_graph.h"

namespace rescueplan::geometry {

namespace detail {
struct MatrixData {
  std::shared_ptr<const VisibilityGraph> graph;
  std::vector<Point> points;
  std::vector<QueryPoint> queries;
  std::vector<double> values;  // row-major
};
}  // namespace detail

namespace {

// Attachments grouped by (circle, slot): only attachments in the same group can be linked by an arc that
// meets no graph node.
using SlotKey = std::uint64_t;
SlotKey slot_key(const detail::Attachment& a) {
  return (static_cast<std::uint64_t>(a.disc) << 32) | static_cast<std::uint32_t>(a.slot + 1);
}
struct SlotMember {
  std::size_t query;
  std::size_t attachment;
};

}  // namespace

DistanceMatrix DistanceMatrix::compute(std::shared_ptr<const detail::VisibilityGraph> graph, std::span<const Point> points) {
  auto data = std::make_shared<detail::MatrixData>();
  data->graph = graph;
  data->points.assign(points.begin(), points.end());
  const std::size_t n = points.size();
  data->queries.reserve(n);
  for (Point p : points) data->queries.push_back(graph->attach(p));
  data->values.assign(n * n, detail::infinity);

  std::unordered_map<SlotKey, std::vector<SlotMember>> slots;
  for (std::size_t q = 0; q < n; ++q)
    for (std::size_t k = 0; k < data->queries[q].attachments.size(); ++k)
      slots[slot_key(data->queries[q].attachments[k])].push_back({q, k});

  std::vector<double> row(n);
  for (std::size_t s = 0; s < n; ++s) {
    const detail::QueryPoint& source = data->queries[s];
    if (source.inside) continue;
    data->values[s * n + s] = 0.0;
    if (s + 1 == n) break;
    // The rest of row s; row t < s was filled by symmetry from earlier sources.
    const detail::SearchTree tree = detail::search_from(*graph, source);
    for (std::size_t t = s + 1; t < n; ++t) {
      const detail::QueryPoint& target = data->queries[t];
      if (target.inside) row[t] = detail::infinity;
      else if (source.point == target.point) row[t] = 0.0;
      else if (graph->sees(source, target)) row[t] = distance(source.point, target.point);
      else row[t] = detail::through_graph(target, tree);
    }
    for (const detail::Attachment& a : source.attachments) {
      const auto group = slots.find(slot_key(a));
      for (const SlotMember& m : group->second) {
        if (m.query <= s || data->queries[m.query].inside) continue;
        const detail::Attachment& b = data->queries[m.query].attachments[m.attachment];
        const double sweep = detail::circle_link_sweep(*graph, a, b);
        if (std::isnan(sweep)) continue;
        const double len = a.segment_length + graph->discs()[a.disc].radius * std::abs(sweep) + b.segment_length;
        row[m.query] = std::min(row[m.query], len);
      }
    }
    for (std::size_t t = s + 1; t < n; ++t) data->values[s * n + t] = data->values[t * n + s] = row[t];
  }
  return DistanceMatrix(std::move(data));
}

std::size_t DistanceMatrix::size() const { return data_->points.size(); }
const std::vector<Point>& DistanceMatrix::points() const { return data_->points; }
std::span<const double> DistanceMatrix::values() const { return data_->values; }

double DistanceMatrix::operator()(std::size_t from, std::size_t to) const {
  if (from >= size() || to >= size()) throw std::out_of_range("DistanceMatrix: index out of range");
  return data_->values[from * size() + to];
}

std::optional<Path> DistanceMatrix::path(std::size_t from, std::size_t to) const {
  if (!is_reachable(from, to)) return std::nullopt;
  if (from > to) return reversed(*path(to, from));
  const auto& source = data_->queries[from];
  const auto& target = data_->queries[to];
  const detail::SearchTree tree = detail::search_from(*data_->graph, source);
  const detail::Route route = detail::best_route(*data_->graph, source, target, tree);
  if (route.kind == detail::Route::Kind::none) return std::nullopt;
  return detail::build_path(*data_->graph, source, target, tree, route);
}

}  // namespace rescueplan::geometry
