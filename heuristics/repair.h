#pragma once
// The repair pass shared by K-Means and the genetic algorithms: it moves tasks off routes that break payload
// or range and reinserts them where they fit. Deterministic (no random draws), documented in docs/heuristics.md.

#include "heuristics/routes.h"

namespace rescueplan::heuristics {

// 1. From each route over payload, remove its heaviest tasks until the load fits; from each route over range,
//    remove the task whose removal shortens it most until it fits (ties: the earlier task).
// 2. Reinsert the removed tasks, heaviest first, each at the cheapest position (least added length) of any
//    route that still fits afterwards. A task that fits nowhere goes to its cheapest position among the
//    vehicles whose payload could carry it alone (or among all), leaving that route infeasible.
// Returns whether every route fits afterwards. Every task stays exactly once.
bool repair_routes(const Instance& instance, const TravelMatrices& travel, Routes& routes);

}  // namespace rescueplan::heuristics
