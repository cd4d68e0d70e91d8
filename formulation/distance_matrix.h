#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace rescueplan {

// A dense square matrix of travel distances in metres. Unreachable pairs hold +infinity, stated through
// `reachable()`, never a large sentinel.
class DistanceMatrix {
 public:
  static constexpr double unreachable = std::numeric_limits<double>::infinity();

  DistanceMatrix() = default;
  explicit DistanceMatrix(std::size_t n, double fill = 0.0) : n_(n), values_(n * n, fill) {}

  std::size_t size() const { return n_; }
  double operator()(std::size_t i, std::size_t j) const { return values_[i * n_ + j]; }
  double& operator()(std::size_t i, std::size_t j) { return values_[i * n_ + j]; }
  bool reachable(std::size_t i, std::size_t j) const { return std::isfinite((*this)(i, j)); }

  friend bool operator==(const DistanceMatrix&, const DistanceMatrix&) = default;

 private:
  std::size_t n_ = 0;
  std::vector<double> values_;
};

}  // namespace rescueplan
