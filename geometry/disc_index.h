#pragma once
// Internal: a uniform grid over disc bounding boxes. A segment query walks the grid columns from the
// segment's first end to its last, so that a blocking test usually stops at the first nearby disc instead of
// scanning all of them (a kd-tree or box_intersection_d box query would hand back every disc in the
// segment's bounding box, which for a map-crossing segment is the whole map). The walk is conservative:
// every disc whose bounding box meets the segment is visited, possibly more than once.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/point.h"

namespace rescueplan::geometry::detail {

class DiscIndex {
 public:
  DiscIndex() = default;
  explicit DiscIndex(std::vector<Disc> discs);

  const std::vector<Disc>& discs() const { return discs_; }
  double max_radius() const { return max_radius_; }

  // Calls visit(disc_index) for the discs in the cells the segment [a, b] crosses, nearest a first, until
  // visit returns true; returns whether it did.
  template <class Visit>
  bool any_along(Point a, Point b, Visit&& visit) const;

  // Calls visit(disc_index) for every disc whose bounding box may meet `box` (with repeats).
  template <class Visit>
  void for_each_near(const Box& box, Visit&& visit) const;

 private:
  int column_of(double x) const { return clamp_cell(std::floor((x - origin_.x) / cell_), columns_); }
  int row_of(double y) const { return clamp_cell(std::floor((y - origin_.y) / cell_), rows_); }
  static int clamp_cell(double c, int count) { return static_cast<int>(std::clamp(c, 0.0, count - 1.0)); }
  template <class Visit>
  bool visit_cell(int column, int row, Visit& visit) const;

  std::vector<Disc> discs_;
  Point origin_;
  double cell_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
  double max_radius_ = 0.0;
  std::vector<std::uint32_t> cell_start_;  // CSR: cell k holds cell_discs_[cell_start_[k] .. cell_start_[k+1])
  std::vector<std::uint32_t> cell_discs_;
};

template <class Visit>
bool DiscIndex::visit_cell(int column, int row, Visit& visit) const {
  const std::size_t cell = static_cast<std::size_t>(row) * columns_ + column;
  for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
    if (visit(static_cast<int>(cell_discs_[k]))) return true;
  return false;
}

template <class Visit>
bool DiscIndex::any_along(Point a, Point b, Visit&& visit) const {
  if (discs_.empty()) return false;
  // A margin of a billionth of a cell absorbs rounding in the slab arithmetic below.
  const double margin = 1e-9 * cell_;
  const double grid_max_x = origin_.x + cell_ * columns_;
  const double grid_max_y = origin_.y + cell_ * rows_;
  if (std::max(a.x, b.x) < origin_.x - margin || std::min(a.x, b.x) > grid_max_x + margin ||
      std::max(a.y, b.y) < origin_.y - margin || std::min(a.y, b.y) > grid_max_y + margin)
    return false;
  const int first_column = column_of(a.x);
  const int last_column = column_of(b.x);
  const int step = last_column >= first_column ? 1 : -1;
  const double dx = b.x - a.x;
  const double lo_x = std::min(a.x, b.x), hi_x = std::max(a.x, b.x);
  for (int column = first_column;; column += step) {
    double y0 = a.y, y1 = b.y;
    if (dx != 0.0) {
      // The part of the segment inside this column's slab, as a y-interval.
      const double slab_lo = std::max(lo_x, origin_.x + cell_ * column);
      const double slab_hi = std::min(hi_x, origin_.x + cell_ * (column + 1));
      y0 = a.y + (b.y - a.y) * std::clamp((slab_lo - a.x) / dx, 0.0, 1.0);
      y1 = a.y + (b.y - a.y) * std::clamp((slab_hi - a.x) / dx, 0.0, 1.0);
      if (dx < 0.0) std::swap(y0, y1);  // keep y0 the end nearer a
    }
    const double y_lo = std::min(y0, y1) - margin, y_hi = std::max(y0, y1) + margin;
    if (y_hi >= origin_.y && y_lo <= grid_max_y) {
      const int row_lo = row_of(y_lo), row_hi = row_of(y_hi);
      if (y1 >= y0) {
        for (int row = row_lo; row <= row_hi; ++row)
          if (visit_cell(column, row, visit)) return true;
      } else {
        for (int row = row_hi; row >= row_lo; --row)
          if (visit_cell(column, row, visit)) return true;
      }
    }
    if (column == last_column) break;
  }
  return false;
}

template <class Visit>
void DiscIndex::for_each_near(const Box& box, Visit&& visit) const {
  if (discs_.empty()) return;
  const double grid_max_x = origin_.x + cell_ * columns_;
  const double grid_max_y = origin_.y + cell_ * rows_;
  if (box.max.x < origin_.x || box.min.x > grid_max_x || box.max.y < origin_.y || box.min.y > grid_max_y) return;
  for (int row = row_of(box.min.y); row <= row_of(box.max.y); ++row)
    for (int column = column_of(box.min.x); column <= column_of(box.max.x); ++column) {
      auto always_continue = [&visit](int disc) {
        visit(disc);
        return false;
      };
      visit_cell(column, row, always_continue);
    }
}

}  // namespace rescueplan::geometry::detail
