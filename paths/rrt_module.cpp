// The table of rescueplan-rrt.so.
#include "core/solver_module.h"
#include "paths/rrt_module.h"

namespace rescueplan::paths {
namespace {

const RrtModule table{&informed_rrt_star};

}  // namespace
}  // namespace rescueplan::paths

RESCUEPLAN_MODULE_EXPORT_TABLE(rescueplan::paths::table)
