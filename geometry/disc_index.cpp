#include "geometry/disc_index.h"

#include <limits>

namespace rescueplan::geometry::detail {

DiscIndex::DiscIndex(std::vector<Disc> discs) : discs_(std::move(discs)) {
  if (discs_.empty()) return;
  Point lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Point hi = -1.0 * lo;
  double radius_sum = 0.0;
  for (const Disc& d : discs_) {
    lo = {std::min(lo.x, d.center.x - d.radius), std::min(lo.y, d.center.y - d.radius)};
    hi = {std::max(hi.x, d.center.x + d.radius), std::max(hi.y, d.center.y + d.radius)};
    max_radius_ = std::max(max_radius_, d.radius);
    radius_sum += d.radius;
  }
  const double width = std::max(hi.x - lo.x, 1e-9), height = std::max(hi.y - lo.y, 1e-9);
  const double count = static_cast<double>(discs_.size());
  // About one disc per cell, but cells no smaller than a typical radius (else a disc fills many cells),
  // and at most 1024 x 1024 cells.
  cell_ = std::max({std::sqrt(width * height / count), radius_sum / count, std::max(width, height) / 1024.0});
  columns_ = static_cast<int>(std::ceil(width / cell_)) + 1;
  rows_ = static_cast<int>(std::ceil(height / cell_)) + 1;
  origin_ = lo;

  // Counting sort of (cell, disc) pairs into CSR form.
  const double margin = 1e-9 * cell_;
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  auto for_each_cell = [&](const Disc& d, auto&& f) {
    for (int row = row_of(d.center.y - d.radius - margin); row <= row_of(d.center.y + d.radius + margin); ++row)
      for (int col = column_of(d.center.x - d.radius - margin); col <= column_of(d.center.x + d.radius + margin);
           ++col)
        f(static_cast<std::size_t>(row) * columns_ + col);
  };
  for (const Disc& d : discs_) for_each_cell(d, [&](std::size_t cell) { ++counts[cell + 1]; });
  for (std::size_t k = 1; k < counts.size(); ++k) counts[k] += counts[k - 1];
  cell_start_ = counts;
  cell_discs_.resize(counts.back());
  for (std::uint32_t i = 0; i < discs_.size(); ++i)
    for_each_cell(discs_[i], [&](std::size_t cell) { cell_discs_[counts[cell]++] = i; });
}

}  // namespace rescueplan::geometry::detail
