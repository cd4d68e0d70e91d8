// The table of rescueplan-exact.so.
#include "core/solver_module.h"
#include "formulation/exact/exact_module.h"

namespace rescueplan::exact {
namespace {

const ExactModule table{
    &solve_milp,
    &column_generation_distance_bound,
    &column_generation_latency_bound,
    &column_generation_makespan_bound,
    &enumerated_master_lp,
    &solve_branch_and_price,
    &detail::set_partitioning_bound,
};

}  // namespace
}  // namespace rescueplan::exact

RESCUEPLAN_MODULE_EXPORT_TABLE(rescueplan::exact::table)
