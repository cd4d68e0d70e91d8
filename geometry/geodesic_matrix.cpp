#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <thread>
#include <unordered_map>

#include "geometry/geodesic_search.h"
#include "geometry/visibility_graph.h"

namespace rescueplan::geometry::detail {
namespace {

// Attachments grouped by (circle, slot): only attachments in the same group can be linked by an arc that
// meets no graph node.
using SlotKey = std::uint64_t;
SlotKey slot_key(const Attachment& a) {
  return (static_cast<std::uint64_t>(a.disc) << 32) | static_cast<std::uint32_t>(a.slot + 1);
}
struct SlotMember {
  std::size_t query;
  std::size_t attachment;
};

}  // namespace

DistanceMatrix geodesic_matrix(const VisibilityGraph& graph, std::span<const Point> points, std::size_t threads) {
  const std::size_t n = points.size();
  std::vector<QueryPoint> queries;
  queries.reserve(n);
  for (Point p : points) queries.push_back(graph.attach(p));
  DistanceMatrix values(n, infinity);

  std::unordered_map<SlotKey, std::vector<SlotMember>> slots;
  for (std::size_t q = 0; q < n; ++q)
    for (std::size_t k = 0; k < queries[q].attachments.size(); ++k)
      slots[slot_key(queries[q].attachments[k])].push_back({q, k});

  // Row s: one Dijkstra from point s; each entry written once, (s, t) and (t, s) for t > s, so rows fill
  // in any order and on any thread to the same matrix.
  auto fill_rows = [&](std::size_t first, std::size_t stride) {
    std::vector<double> row(n);
    for (std::size_t s = first; s < n; s += stride) {
      const QueryPoint& source = queries[s];
      if (source.inside) continue;
      values(s, s) = 0.0;
      if (s + 1 == n) continue;
      const SearchTree tree = search_from(graph, source);
      for (std::size_t t = s + 1; t < n; ++t) {
        const QueryPoint& target = queries[t];
        if (target.inside) row[t] = infinity;
        else if (source.point == target.point) row[t] = 0.0;
        else if (graph.sees(source, target)) row[t] = distance(source.point, target.point);
        else row[t] = through_graph(target, tree);
      }
      for (const Attachment& a : source.attachments) {
        const auto group = slots.find(slot_key(a));
        for (const SlotMember& m : group->second) {
          if (m.query <= s || queries[m.query].inside) continue;
          const Attachment& b = queries[m.query].attachments[m.attachment];
          const double sweep = circle_link_sweep(graph, a, b);
          if (std::isnan(sweep)) continue;
          const double len = a.segment_length + graph.discs()[a.disc].radius * std::abs(sweep) + b.segment_length;
          row[m.query] = std::min(row[m.query], len);
        }
      }
      for (std::size_t t = s + 1; t < n; ++t) values(s, t) = values(t, s) = row[t];
    }
  };
  // Rows dealt out in turn (row s costs one Dijkstra whatever s), a thread per core up to one per 64 rows.
  std::size_t workers = threads > 0 ? threads : std::max<unsigned>(std::thread::hardware_concurrency(), 1u);
  workers = std::clamp<std::size_t>(std::min(workers, n / 64 + 1), 1, 64);
  std::vector<std::exception_ptr> failures(workers);
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w)
    pool.emplace_back([&, w] {
      try {
        fill_rows(w, workers);
      } catch (...) {
        failures[w] = std::current_exception();
      }
    });
  try {
    fill_rows(0, workers);
  } catch (...) {
    failures[0] = std::current_exception();
  }
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& f : failures)
    if (f) std::rethrow_exception(f);
  return values;
}

}  // namespace rescueplan::geometry::detail
