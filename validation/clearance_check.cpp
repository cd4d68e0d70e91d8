#include "validation/clearance_check.h"

#include "geometry/clearance.h"
#include "geometry/obstacle_field.h"

namespace rescueplan::validation {

std::vector<ClearanceBreach> clearance_breaches(const Instance& instance, VehicleKind kind,
                                                std::span<const geometry::Point> path, double tolerance_m) {
  std::vector<ClearanceBreach> breaches;
  std::vector<std::size_t> owner;  // obstacle index of each disc
  std::vector<geometry::Disc> shrunk;
  for (std::size_t k = 0; k < instance.obstacles().size(); ++k) {
    const Obstacle& o = instance.obstacles()[k];
    if (!o.blocks_kind(kind)) continue;
    // Shrinking by the tolerance lets a segment that touches the inflated circle up to rounding pass, while
    // the exact predicate still decides everything deeper.
    shrunk.push_back({o.center, o.radius_m + instance.safety_distance_m() - tolerance_m});
    owner.push_back(k);
  }
  if (shrunk.empty() || path.size() < 2) return breaches;
  const geometry::ObstacleField field(shrunk);
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    for (const std::size_t d : field.blocking(path[s], path[s + 1])) {
      const Obstacle& o = instance.obstacles()[owner[d]];
      const double to_center = geometry::distance_to_segment(o.center, path[s], path[s + 1]);
      breaches.push_back({s, owner[d], to_center - o.radius_m, o.radius_m + instance.safety_distance_m() - to_center});
    }
  }
  return breaches;
}

}  // namespace rescueplan::validation
