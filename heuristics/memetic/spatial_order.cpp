#include "heuristics/memetic/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

namespace rescueplan::heuristics::memetic {

namespace {

// The distance along the Hilbert curve of order 16 of the cell (x, y), both in [0, 2^16).
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  constexpr std::uint32_t side = 1u << 16;
  std::uint64_t d = 0;
  for (std::uint32_t s = side / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant so that the curve inside it starts where the last one ended
      if (rx == 1) {
        x = side - 1 - x;
        y = side - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

}  // namespace

std::vector<std::size_t> hilbert_order(const Instance& instance) {
  const auto& tasks = instance.tasks();
  std::vector<std::size_t> order(tasks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (tasks.empty()) return order;
  double x0 = tasks[0].position.x, x1 = x0, y0 = tasks[0].position.y, y1 = y0;
  for (const Task& t : tasks) {
    x0 = std::min(x0, t.position.x);
    x1 = std::max(x1, t.position.x);
    y0 = std::min(y0, t.position.y);
    y1 = std::max(y1, t.position.y);
  }
  // One scale for both axes, so that the curve's cells are square.
  const double span = std::max({x1 - x0, y1 - y0, 1e-300});
  auto cell = [&](double v, double lo) {
    const double c = std::floor((v - lo) / span * 65535.0);
    return static_cast<std::uint32_t>(std::clamp(c, 0.0, 65535.0));
  };
  std::vector<std::uint64_t> key(tasks.size());
  for (std::size_t t = 0; t < tasks.size(); ++t) key[t] = hilbert_index(cell(tasks[t].position.x, x0), cell(tasks[t].position.y, y0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

Reordered reorder_tasks(const Instance& instance, const TravelMatrices& travel, std::span<const std::size_t> order) {
  Instance::Data data = instance.data();
  data.tasks.clear();
  for (std::size_t t : order) data.tasks.push_back(instance.tasks()[t]);
  std::vector<std::size_t> node_of(order.size() + 1, 0);
  for (std::size_t k = 0; k < order.size(); ++k) node_of[k + 1] = order[k] + 1;
  if (data.fixed_distances) data.fixed_distances->matrix = permuted(data.fixed_distances->matrix, node_of);
  TravelMatrices matrices{permuted(travel.air, node_of), permuted(travel.ground, node_of)};
  return {Instance(std::move(data)), std::move(matrices), std::move(node_of)};
}

}  // namespace rescueplan::heuristics::memetic
