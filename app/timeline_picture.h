#pragma once
// The plan as a Gantt chart, drawn with cairo: one row per vehicle, each sortie a bar from leaving the base
// to coming back, the turnaround between sorties as a gap, each arrival a tick coloured by the task's
// priority, and each deadline a red mark on the row of the vehicle serving that task (joined to a late
// arrival by a red line). Times come from the evaluator (formulation/evaluate.h), the validator's rule.

#include <filesystem>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace rescueplan::app {

// An instant marked across every row with its label (`simulate --picture`: each replanning, and why).
struct TimeMarker {
  double time_s = 0.0;
  std::string label;
};

// PNG or SVG by the file's extension; written atomically. Throws std::invalid_argument on another extension.
void draw_timeline(const Instance& instance, const Plan& plan, const std::filesystem::path& file,
                   const std::vector<TimeMarker>& instants = {});

}  // namespace rescueplan::app
