#pragma once
// Reasons, found without any search, why an instance cannot have a feasible plan: a solver can then write
// an infeasible plan at once instead of searching until its time limit, and `rescueplan check` can say so.

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan {

// Every reason that holds, one sentence each, naming the tasks and types concerned; empty when none does
// (which does not prove that a plan exists). Two tests, each a proof when it fires:
// - the total demand exceeds what the whole fleet can carry: the sum over types of count x payload x
//   sorties (one sortie per vehicle: the model has no multi-sortie vehicles yet);
// - a task that no vehicle type with vehicles can serve alone: its demand over the payload, or the round
//   trip base -> task -> base over the range (or unreachable) by the type's kind's distances. Range is only
//   judged on matrices closed under shortest paths (geometry's geodesic or straight-line distances); a
//   matrix fixed by a benchmark file need not obey the triangle inequality, so there only payload counts.
std::vector<std::string> obvious_infeasibility(const Instance& instance, const TravelMatrices& travel);

}  // namespace rescueplan
