// The table of rescueplan-ceres.so.
#include "core/solver_module.h"
#include "smoothing/smoothing_modules.h"

namespace rescueplan::smoothing {
namespace {

const CeresModule table{&detail::solve_with_ceres};

}  // namespace
}  // namespace rescueplan::smoothing

RESCUEPLAN_MODULE_EXPORT_TABLE(rescueplan::smoothing::table)
