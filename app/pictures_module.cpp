// The table of rescueplan-pictures.so.
#include "app/picture_modules.h"
#include "core/solver_module.h"

namespace rescueplan::app {
namespace {

const PicturesModule table{&bar_chart, &line_chart, &draw_plan, &draw_timeline};

}  // namespace
}  // namespace rescueplan::app

RESCUEPLAN_MODULE_EXPORT_TABLE(rescueplan::app::table)
