#include "formulation/exact/held_karp.h"

#include <fmt/format.h>
#include <stdexcept>

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::uint8_t none = 0xff;

}  // namespace

SubsetTours::SubsetTours(const DistanceMatrix& m, std::size_t num_tasks) : n_(num_tasks) {
  if (n_ > held_karp_max_tasks)
    throw std::invalid_argument(
        fmt::format("Held-Karp: {} tasks exceed the limit of {} (2^n n states)", n_, held_karp_max_tasks));
  if (m.size() < n_ + 1)
    throw std::invalid_argument(fmt::format("Held-Karp: matrix of size {} for {} tasks", m.size(), n_));
  const std::size_t full = std::size_t{1} << n_;
  best_.assign(full, inf);
  last_.assign(full, none);
  parent_.assign(full * n_, none);
  best_[0] = 0.0;
  if (n_ == 0) return;

  // path[s * n + j]: the shortest path from the base through exactly the tasks of s, ending at j in s.
  std::vector<double> path(full * n_, inf);
  for (std::size_t j = 0; j < n_; ++j) path[(std::size_t{1} << j) * n_ + j] = m(0, j + 1);
  for (std::size_t s = 1; s < full; ++s) {
    const double* row = &path[s * n_];
    for (std::size_t j = 0; j < n_; ++j) {
      if (!(s >> j & 1) || row[j] == inf) continue;
      const double back = row[j] + m(j + 1, 0);
      if (back < best_[s]) {
        best_[s] = back;
        last_[s] = static_cast<std::uint8_t>(j);
      }
      for (std::size_t k = 0; k < n_; ++k) {
        if (s >> k & 1) continue;
        const std::size_t next = (s | std::size_t{1} << k) * n_ + k;
        const double cand = row[j] + m(j + 1, k + 1);
        if (cand < path[next]) {
          path[next] = cand;
          parent_[next] = static_cast<std::uint8_t>(j);
        }
      }
    }
  }
}

std::vector<std::size_t> SubsetTours::order(TaskMask s) const {
  std::vector<std::size_t> tour;
  if (s == 0 || last_[s] == none) return tour;
  std::size_t mask = s;
  std::size_t j = last_[s];
  while (j != none) {
    tour.push_back(j);
    const std::uint8_t before = parent_[mask * n_ + j];
    mask &= ~(std::size_t{1} << j);
    j = before;
  }
  return {tour.rbegin(), tour.rend()};
}

Tour held_karp(const DistanceMatrix& m, std::span<const std::size_t> tasks) {
  const std::size_t k = tasks.size();
  if (k > held_karp_max_tasks)
    throw std::invalid_argument(
        fmt::format("Held-Karp: {} tasks exceed the limit of {}", k, held_karp_max_tasks));
  std::vector<bool> seen(m.size(), false);
  for (std::size_t t : tasks) {
    if (t + 1 >= m.size()) throw std::invalid_argument(fmt::format("Held-Karp: task index {} out of range", t));
    if (seen[t + 1]) throw std::invalid_argument(fmt::format("Held-Karp: task index {} repeated", t));
    seen[t + 1] = true;
  }
  DistanceMatrix sub(k + 1);
  for (std::size_t i = 0; i <= k; ++i)
    for (std::size_t j = 0; j <= k; ++j) sub(i, j) = m(i == 0 ? 0 : tasks[i - 1] + 1, j == 0 ? 0 : tasks[j - 1] + 1);
  const SubsetTours tours(sub, k);
  const TaskMask all = static_cast<TaskMask>((std::size_t{1} << k) - 1);
  Tour result;
  result.length_m = tours.length(all);
  for (std::size_t local : tours.order(all)) result.order.push_back(tasks[local]);
  return result;
}

}  // namespace rescueplan::exact
