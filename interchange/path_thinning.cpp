#include "interchange/path_thinning.h"

#include <algorithm>
#include <utility>

#include "geometry/clearance.h"

namespace rescueplan::interchange {

using geometry::Point;

geometry::Polyline thin_path(std::span<const Point> path, std::span<const geometry::Disc> discs, double tolerance_m,
                             std::span<const std::size_t> pinned) {
  if (path.size() <= 2) return {path.begin(), path.end()};
  std::vector<bool> keep(path.size(), false);
  keep.front() = keep.back() = true;
  for (std::size_t i : pinned)
    if (i < path.size()) keep[i] = true;

  // Each pair of consecutive pinned vertices is simplified on its own, so no shortcut skips a task.
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  for (std::size_t start = 0, i = 1; i < path.size(); ++i)
    if (keep[i]) {
      ranges.emplace_back(start, i);
      start = i;
    }
  while (!ranges.empty()) {
    const auto [a, b] = ranges.back();
    ranges.pop_back();
    if (b - a < 2) continue;
    std::size_t farthest = a + 1;
    double deviation = -1.0;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = geometry::distance_to_segment(path[i], path[a], path[b]);
      if (d > deviation) {
        deviation = d;
        farthest = i;
      }
    }
    if (deviation <= tolerance_m && geometry::segment_is_clear(path[a], path[b], discs)) continue;
    keep[farthest] = true;
    ranges.emplace_back(a, farthest);
    ranges.emplace_back(farthest, b);
  }
  geometry::Polyline out;
  for (std::size_t i = 0; i < path.size(); ++i)
    if (keep[i]) out.push_back(path[i]);
  return out;
}

}  // namespace rescueplan::interchange
