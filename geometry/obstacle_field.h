#pragma once
// The one validity interface: "is this point / segment / polyline clear of the discs that block this
// vehicle kind, and by how much?" Planner, smoother and validator all ask an ObstacleField, built once per
// disc set (typically blocking_discs(...) for one kind). Immutable and cheap to copy (shared index), so
// it is safe to query from several threads.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::geometry {

namespace detail {
class DiscIndex;
}

class ObstacleField {
 public:
  ObstacleField();  // no obstacles: everything is clear
  explicit ObstacleField(std::vector<Disc> discs);

  // Exact (CGAL filtered predicates). A disc's interior is open: touching a boundary is clear.
  bool is_clear(Point p) const;
  bool is_clear(Point a, Point b) const;  // the closed segment enters no open disc interior
  bool is_clear(std::span<const Point> polyline) const;
  // The discs whose open interior the closed segment enters (indices into discs(), increasing): which
  // obstacles a segment that is not clear runs into. Exact, as is_clear.
  std::vector<std::size_t> blocking(Point a, Point b) const;

  // Candidates for "which discs come within `distance` of p": every disc whose boundary does (and possibly
  // a few just beyond it, from the index's cells), as increasing indices into discs(). Callers test each
  // with their own criterion; the point is not to test all discs.
  std::vector<std::size_t> near(Point p, double distance) const;

  // Distance to the nearest disc boundary (metres), negative inside a disc; +infinity without discs.
  // Floating point: use is_clear for yes/no decisions.
  double clearance(Point p) const;
  double clearance(Point a, Point b) const;
  double clearance(std::span<const Point> polyline) const;

  const std::vector<Disc>& discs() const;

 private:
  std::shared_ptr<const detail::DiscIndex> index_;
};

}  // namespace rescueplan::geometry
