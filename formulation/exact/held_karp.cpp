#include "formulation/exact/held_karp.h"

#include <bit>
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

// One tour by pulling: each state path(t, k) takes its minimum over the tasks j of t - k, walking only the set
// bits, and no per-subset tour is kept. SubsetTours pushes path(s, j) + m(j, k) into path(s + k, k) for s in
// increasing order and j increasing in s, keeping the first strict minimum; every candidate of path(t, k)
// comes from the one s = t - k, so pulling over j increasing in s compares the same sums in the same order
// and gives the same tour, ties included (tests/exact/held_karp_test.cpp). About four times faster on the
// memetic's short routes, which it resequences at the end of every local search.
Tour held_karp(const DistanceMatrix& m, std::span<const std::size_t> tasks) {
  const std::size_t n = tasks.size();
  if (n > held_karp_max_tasks)
    throw std::invalid_argument(
        fmt::format("Held-Karp: {} tasks exceed the limit of {}", n, held_karp_max_tasks));
  std::vector<bool> seen(m.size(), false);
  for (std::size_t t : tasks) {
    if (t + 1 >= m.size()) throw std::invalid_argument(fmt::format("Held-Karp: task index {} out of range", t));
    if (seen[t + 1]) throw std::invalid_argument(fmt::format("Held-Karp: task index {} repeated", t));
    seen[t + 1] = true;
  }
  Tour result;
  if (n == 0) {
    result.length_m = 0.0;
    return result;
  }
  const std::size_t size = n + 1;  // local 0 the base, k + 1 task k
  std::vector<double> d(size * size);
  for (std::size_t i = 0; i < size; ++i)
    for (std::size_t j = 0; j < size; ++j) d[i * size + j] = m(i == 0 ? 0 : tasks[i - 1] + 1, j == 0 ? 0 : tasks[j - 1] + 1);
  const std::size_t full = std::size_t{1} << n;
  std::vector<double> path(full * n, inf);
  std::vector<std::uint8_t> parent(full * n, none);
  for (std::size_t j = 0; j < n; ++j) path[(std::size_t{1} << j) * n + j] = d[j + 1];
  for (std::size_t t = 1; t < full; ++t) {
    if (std::has_single_bit(t)) continue;
    for (std::size_t kb = t; kb != 0; kb &= kb - 1) {
      const auto k = static_cast<std::size_t>(std::countr_zero(kb));
      const std::size_t s = t & ~(std::size_t{1} << k);
      const double* row = &path[s * n];
      double best = inf;
      std::uint8_t from = none;
      for (std::size_t jb = s; jb != 0; jb &= jb - 1) {
        const auto j = static_cast<std::size_t>(std::countr_zero(jb));
        if (row[j] == inf) continue;
        const double cand = row[j] + d[(j + 1) * size + k + 1];
        if (cand < best) {
          best = cand;
          from = static_cast<std::uint8_t>(j);
        }
      }
      path[t * n + k] = best;
      parent[t * n + k] = from;
    }
  }
  const std::size_t all = full - 1;
  std::size_t last = n;
  for (std::size_t j = 0; j < n; ++j) {
    if (path[all * n + j] == inf) continue;
    const double back = path[all * n + j] + d[(j + 1) * size];
    if (back < result.length_m) {
      result.length_m = back;
      last = j;
    }
  }
  if (last == n) return result;  // no finite tour
  result.order.resize(n);
  std::size_t mask = all, j = last;
  for (std::size_t pos = n; pos-- > 0;) {
    result.order[pos] = tasks[j];
    const std::uint8_t before = parent[mask * n + j];
    mask &= ~(std::size_t{1} << j);
    j = before;
  }
  return result;
}

}  // namespace rescueplan::exact
