#pragma once
// Reasons, found without any search, why an instance cannot have a feasible plan: a solver can then write
// an infeasible plan at once instead of searching until its time limit, and `rescueplan check` can say so.

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/travel_matrices.h"

namespace rescueplan {

// Every reason that holds, one sentence each, naming the tasks and types concerned; empty when none does
// (which does not prove that a plan exists). Three tests, each a proof when it fires:
// - the total demand exceeds what the whole fleet can carry: the sum over types of count x payload x
//   sorties (payload holds per sortie);
// - a task that no vehicle type with vehicles can serve alone: its demand over the payload, or the round
//   trip base -> task -> base over the range (or unreachable) by the type's kind's distances. Range is only
//   judged on matrices closed under shortest paths (geometry's geodesic or straight-line distances); a
//   matrix fixed by a benchmark file need not obey the triangle inequality, so there only payload counts.
// - a task whose deadline comes before its earliest possible arrival (below), judged on closed matrices only.
std::vector<std::string> obvious_infeasibility(const Instance& instance, const TravelMatrices& travel);

// Per task, the earliest time any vehicle could reach it: the direct trip from the base at time 0 by the
// fastest type that could serve it alone (payload, and the round trip within range); +infinity when no
// type can. On a matrix closed under shortest paths no route reaches the task sooner, so it is a valid
// lower bound on the task's arrival in every plan. On a fixed (benchmark) matrix only payload is judged.
std::vector<double> earliest_arrivals(const Instance& instance, const TravelMatrices& travel);

}  // namespace rescueplan
