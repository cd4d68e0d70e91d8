#pragma once
// The map of a plan, drawn with cairo (the paper's Fig. 7): obstacles shaded by kind, base, labelled tasks,
// UAV paths solid and UGV paths dashed, one colour per vehicle, a legend and a scale bar.

#include <filesystem>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan::app {

// What happened during a mission, marked on its map (`simulate --picture`): a task that became known, an
// obstacle that appeared (its disc, dashed), a vehicle lost where it stopped. The label says when.
struct MapMarker {
  enum class Kind { new_task, obstacle, vehicle_lost };
  Kind kind = Kind::new_task;
  geometry::Point at;
  double radius_m = 0.0;  // obstacle: its radius
  std::string label;
};

// PNG or SVG by the file's extension; written atomically. Throws std::invalid_argument on another extension.
void draw_plan(const Instance& instance, const Plan& plan, const std::filesystem::path& file,
               const std::vector<MapMarker>& markers = {});

}  // namespace rescueplan::app
