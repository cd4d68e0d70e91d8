#pragma once
// The map of a plan, drawn with cairo (the paper's Fig. 7): obstacles shaded by kind, base, labelled tasks,
// UAV paths solid and UGV paths dashed, one colour per vehicle, a legend and a scale bar.

#include <filesystem>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan::app {

// PNG or SVG by the file's extension; written atomically. Throws std::invalid_argument on another extension.
void draw_plan(const Instance& instance, const Plan& plan, const std::filesystem::path& file);

}  // namespace rescueplan::app
