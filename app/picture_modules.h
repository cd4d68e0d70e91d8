#pragma once

// The entry points of rescueplan-pictures.so (core/solver_module.h): the pictures and charts drawn with
// cairo.

#include "app/charts.h"
#include "app/plan_picture.h"
#include "app/timeline_picture.h"

namespace rescueplan::app {

struct PicturesModule {
  static constexpr const char* name = "pictures";
  static constexpr const char* needs = "cairo, for pictures";
  decltype(&app::bar_chart) bar_chart;
  decltype(&app::line_chart) line_chart;
  decltype(&app::draw_plan) draw_plan;
  decltype(&app::draw_timeline) draw_timeline;
};

}  // namespace rescueplan::app
