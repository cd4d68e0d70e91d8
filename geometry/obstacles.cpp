#include "geometry/obstacles.h"

#include <cmath>
#include <stdexcept>

namespace rescueplan::geometry {

std::vector<Disc> blocking_discs(std::span<const Obstacle> obstacles, double safety_distance, VehicleKind kind) {
  if (!(safety_distance >= 0.0) || !std::isfinite(safety_distance))
    throw std::invalid_argument("blocking_discs: safety_distance must be finite and >= 0");
  std::vector<Disc> discs;
  discs.reserve(obstacles.size());
  for (const Obstacle& obstacle : obstacles) {
    if (!(obstacle.disc.radius >= 0.0) || !std::isfinite(obstacle.disc.radius))
      throw std::invalid_argument("blocking_discs: obstacle radius must be finite and >= 0");
    if (kind == VehicleKind::air && !obstacle.blocks_air) continue;
    discs.push_back({obstacle.disc.center, obstacle.disc.radius + safety_distance});
  }
  return discs;
}

}  // namespace rescueplan::geometry
