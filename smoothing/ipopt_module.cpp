// The table of rescueplan-ipopt.so.
#include "core/solver_module.h"
#include "smoothing/smoothing_modules.h"

namespace rescueplan::smoothing {
namespace {

const IpoptModule table{&cross_check_with_ipopt};

}  // namespace
}  // namespace rescueplan::smoothing

RESCUEPLAN_MODULE_EXPORT_TABLE(rescueplan::smoothing::table)
