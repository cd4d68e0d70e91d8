#pragma once
// Internal to branch-and-price: rounded capacity cuts. For a set S of tasks, every plan enters S at least
// ceil(d(S) / Q) times, d(S) its demand and Q the largest payload of the fleet (one route carries at most
// Q of it). In the route master this reads sum_r (arcs of route r entering S) x_r >= ceil(d(S) / Q).
//
// The separation is heuristic, as in most branch-and-cut codes for routing (an exact one is NP-hard): the
// connected components of the fractional solution's support, sets grown greedily from each task along its
// heaviest edges, and a tabu search over adding and dropping tasks led by the violation. A cut it misses only
// leaves the bound weaker; every cut it returns is valid.

#include <cstddef>
#include <vector>

namespace rescueplan::exact::detail {

struct CapacityCut {
  std::vector<bool> in_set;  // by task
  double rhs = 0.0;          // ceil(d(S) / Q), at least 2 (a set is always entered once)
  double violation = 0.0;    // rhs less the solution's flow into S
};

// `flow` by node index (0 the base, t + 1 task t), row-major over (tasks + 1)^2: the solution's arc flows
// summed over the vehicle types. At most `max_cuts` cuts violated by more than `min_violation`, most
// violated first, each set once.
std::vector<CapacityCut> separate_capacity_cuts(const std::vector<double>& flow, const std::vector<double>& demand_kg,
                                                double capacity_kg, std::size_t max_cuts, double min_violation = 1e-3);

// How many times the route (a visiting order of tasks from the base and back) enters the cut's set.
int entries_into(const CapacityCut& cut, const std::vector<std::size_t>& route);

}  // namespace rescueplan::exact::detail
