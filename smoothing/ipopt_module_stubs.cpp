// The executable's Ipopt cross-check: loads rescueplan-ipopt.so on first use (core/solver_module.h).
#include "core/solver_module.h"
#include "smoothing/smoothing_modules.h"

namespace rescueplan::smoothing {

CrossCheckResult cross_check_with_ipopt(const SmoothingInput& input, const SmoothingOptions& options,
                                        const CrossCheckOptions& check) {
  return solver_module::table<IpoptModule>().cross_check_with_ipopt(input, options, check);
}

}  // namespace rescueplan::smoothing
