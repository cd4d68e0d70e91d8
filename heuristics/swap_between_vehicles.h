#pragma once
// Mutation: exchange one task of one vehicle with one task of another (the paper's "swapping tasks between
// different vehicles"). Route sizes stay the same.

#include "core/random.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics {

struct SwapBetweenVehicles {
  // False (routes unchanged) when fewer than two vehicles have tasks.
  static bool apply(Routes& routes, Rng& rng);
};

}  // namespace rescueplan::heuristics
