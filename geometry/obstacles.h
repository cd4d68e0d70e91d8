#pragma once
// Which obstacles block which vehicle kind. The scenario model owns the obstacles; it calls this to get
// the disc set that a vehicle kind must avoid, already inflated by the safety distance.

#include <span>
#include <vector>

#include "geometry/point.h"
#include "geometry/vehicle_kind.h"

namespace rescueplan::geometry {

// A raw obstacle: blocks_air is true for "blocks": "all", false for "blocks": "ground".
struct Obstacle {
  Disc disc;
  bool blocks_air = true;
};

// The discs that block `kind`, each inflated by `safety_distance` (radius + safety_distance), in input
// order. Air vehicles avoid only obstacles with blocks_air; ground vehicles avoid every obstacle.
// Throws std::invalid_argument on a negative safety distance or a negative radius.
std::vector<Disc> blocking_discs(std::span<const Obstacle> obstacles, double safety_distance, VehicleKind kind);

}  // namespace rescueplan::geometry
