#pragma once
// Mutation: reverse a stretch of one vehicle's route (the paper's "rearranging the local task order").

#include "core/random.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics {

struct ReverseWithinRoute {
  // False (routes unchanged) when no route has two tasks.
  static bool apply(Routes& routes, Rng& rng);
};

}  // namespace rescueplan::heuristics
