#pragma once
// Curvature along the paths of a plan (the smoothing issue's optional picture): for every route whose
// vehicle type has a turning radius, the validator's discrete curvature (geometry/turning_radius.h)
// against distance along the path, with each type's limit 1 / min_turn_radius as a dashed line. When no
// type has a limit, every route is drawn.

#include <filesystem>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan::app {

// PNG or SVG by the file's extension; written atomically. Throws std::invalid_argument on another extension.
void draw_curvature(const Instance& instance, const Plan& plan, const std::filesystem::path& file);

}  // namespace rescueplan::app
