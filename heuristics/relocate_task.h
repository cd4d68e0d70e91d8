#pragma once
// Mutation: move one task to a random position of another vehicle's route, so route sizes change (swaps
// alone would keep them).

#include "core/random.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics {

struct RelocateTask {
  // False (routes unchanged) with fewer than two vehicles or no task.
  static bool apply(Routes& routes, Rng& rng);
};

}  // namespace rescueplan::heuristics
