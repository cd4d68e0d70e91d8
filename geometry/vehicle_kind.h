#pragma once
// The two ways of moving. Each kind has its own obstacle set and therefore its own geodesic matrix.

namespace rescueplan::geometry {

enum class VehicleKind { air, ground };

}  // namespace rescueplan::geometry
