#include "smoothing/turn_loops.h"

namespace rescueplan::smoothing::detail {

void seed_turn_loops(WaypointProblem& problem, const SmoothingInput& input, const SmoothingOptions& options) {
  (void)problem;
  (void)input;
  (void)options;
}

}  // namespace rescueplan::smoothing::detail
