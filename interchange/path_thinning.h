#pragma once
// Fewer waypoints for a mission file: Douglas-Peucker simplification that never trades safety for it.

#include <span>
#include <vector>

#include "geometry/polyline.h"

namespace rescueplan::interchange {

// The path with interior vertices dropped where the path deviates from the shortcut by at most
// `tolerance_m`, a shortcut being taken only when it does not enter any of `discs` (the obstacles that
// block the vehicle, inflated by the safety distance: geometry::segment_is_clear, exact), so the thinned
// path keeps the clearance the plan had. Vertices whose index is in `pinned` (the base, the tasks) and the
// two ends are always kept. Iterative: a path of any length thins without deep recursion.
geometry::Polyline thin_path(std::span<const geometry::Point> path, std::span<const geometry::Disc> discs,
                             double tolerance_m, std::span<const std::size_t> pinned = {});

}  // namespace rescueplan::interchange
