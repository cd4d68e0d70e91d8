#pragma once
// The one distance matrix of rescueplan: dense, square, metres, row-major. Geometry's geodesic matrices
// (ShortestPaths::distance_matrix), the travel matrices every method reads, and the fixed distances of
// benchmark files are all this type. Paths between the points are not kept here: ask the ShortestPaths that
// made the matrix (ShortestPaths::path).

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

namespace rescueplan {

// Unreachable pairs hold +infinity, never a large sentinel.
inline bool is_reachable(double distance) { return std::isfinite(distance); }

class DistanceMatrix {
 public:
  static constexpr double unreachable = std::numeric_limits<double>::infinity();

  DistanceMatrix() = default;
  explicit DistanceMatrix(std::size_t n, double fill = 0.0) : n_(n), values_(n * n, fill) {}

  std::size_t size() const { return n_; }
  double operator()(std::size_t i, std::size_t j) const { return values_[i * n_ + j]; }
  double& operator()(std::size_t i, std::size_t j) { return values_[i * n_ + j]; }
  // Checked: throws std::out_of_range for an index >= size().
  double at(std::size_t i, std::size_t j) const {
    if (i >= n_ || j >= n_) throw std::out_of_range("DistanceMatrix: index out of range");
    return (*this)(i, j);
  }
  bool reachable(std::size_t i, std::size_t j) const { return is_reachable((*this)(i, j)); }
  // Row-major, size() * size().
  std::span<const double> values() const { return values_; }

  friend bool operator==(const DistanceMatrix&, const DistanceMatrix&) = default;

 private:
  std::size_t n_ = 0;
  std::vector<double> values_;
};

// The matrix with its points listed in `order` (indices into m): entry (i, j) is m(order[i], order[j]), for
// a permutation or a selection of m's points.
inline DistanceMatrix permuted(const DistanceMatrix& m, std::span<const std::size_t> order) {
  DistanceMatrix out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = 0; j < order.size(); ++j) out(i, j) = m(order[i], order[j]);
  return out;
}

}  // namespace rescueplan
