#include "geometry/obstacle_field.h"

#include <algorithm>
#include <limits>

#include "geometry/clearance.h"
#include "geometry/disc_index.h"
#include "geometry/exact_predicates.h"

namespace rescueplan::geometry {

ObstacleField::ObstacleField() : index_(std::make_shared<const detail::DiscIndex>()) {}

ObstacleField::ObstacleField(std::vector<Disc> discs)
    : index_(std::make_shared<const detail::DiscIndex>(std::move(discs))) {}

const std::vector<Disc>& ObstacleField::discs() const { return index_->discs(); }

bool ObstacleField::is_clear(Point p) const { return is_clear(p, p); }

bool ObstacleField::is_clear(Point a, Point b) const {
  const auto& discs = index_->discs();
  return !index_->any_along(a, b, [&](int k) { return exact::segment_enters(a, b, discs[k]); });
}

bool ObstacleField::is_clear(std::span<const Point> polyline) const {
  if (polyline.size() == 1) return is_clear(polyline[0]);
  for (std::size_t i = 1; i < polyline.size(); ++i)
    if (!is_clear(polyline[i - 1], polyline[i])) return false;
  return true;
}

std::vector<std::size_t> ObstacleField::blocking(Point a, Point b) const {
  const auto& discs = index_->discs();
  std::vector<std::size_t> out;
  index_->any_along(a, b, [&](int k) {
    if (exact::segment_enters(a, b, discs[k])) out.push_back(static_cast<std::size_t>(k));
    return false;
  });
  // The walk may visit a disc once per cell it shares with the segment.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::size_t> ObstacleField::near(Point p, double distance) const {
  std::vector<std::size_t> out;
  // A disc whose boundary is within `distance` of p has its bounding box within `distance` of p in both
  // coordinates.
  const Box box{{p.x - distance, p.y - distance}, {p.x + distance, p.y + distance}};
  index_->for_each_near(box, [&](int k) { out.push_back(static_cast<std::size_t>(k)); });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double ObstacleField::clearance(Point p) const { return clearance(p, p); }

double ObstacleField::clearance(Point a, Point b) const {
  const auto& discs = index_->discs();
  if (discs.empty()) return std::numeric_limits<double>::infinity();
  // Grow a search margin around the segment until the nearest boundary found lies within it: every disc
  // whose boundary is within `margin` of the segment has its bounding box inside the enlarged box.
  const Box bounds{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
  for (double margin = std::max(index_->max_radius(), 1.0);; margin *= 2.0) {
    double best = std::numeric_limits<double>::infinity();
    const Box box{{bounds.min.x - margin, bounds.min.y - margin}, {bounds.max.x + margin, bounds.max.y + margin}};
    index_->for_each_near(box, [&](int k) {
      best = std::min(best, distance_to_segment(discs[k].center, a, b) - discs[k].radius);
    });
    if (best <= margin) return best;
    if (margin > 1e12) return segment_clearance(a, b, discs);
  }
}

double ObstacleField::clearance(std::span<const Point> polyline) const {
  if (polyline.size() == 1) return clearance(polyline[0]);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < polyline.size(); ++i) best = std::min(best, clearance(polyline[i - 1], polyline[i]));
  return best;
}

}  // namespace rescueplan::geometry
