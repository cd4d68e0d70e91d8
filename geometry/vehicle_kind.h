#pragma once

namespace rescueplan::geometry {

// How a vehicle moves: air vehicles fly over obstacles that block only the ground.
enum class VehicleKind { air, ground };

}  // namespace rescueplan::geometry
