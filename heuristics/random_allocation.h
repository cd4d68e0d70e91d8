#pragma once
// The paper's "Random Assignment" baseline.

#include <cstdint>
#include <string>

#include "core/random.h"
#include "formulation/assignment.h"

namespace rescueplan::heuristics {

struct RandomOptions {
  std::int64_t seed = -1;  // recorded only (the Rng passed in must come from it); -1: not recorded

  std::string invalid_reason() const;
  void record(MethodRecord& method) const;
};

// Tasks in random order, each appended to a random vehicle that still has the payload for it, preferring
// (uniformly among) those whose range still allows the route with it. When no vehicle has the payload left
// the task goes to the vehicle with the most payload left and the result is infeasible, saying which task;
// a range that no vehicle can keep also ends infeasible. Method record: "allocation": "random".
SolveResult allocate_random(const Instance& instance, const TravelMatrices& travel, const RandomOptions& options, Rng& rng);

}  // namespace rescueplan::heuristics
