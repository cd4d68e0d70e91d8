#pragma once
// Internal to column generation and branch-and-price: dynamic ng-neighbourhoods (Roberti and Mingozzi 2014,
// docs/exact.md). Where the LP uses a route that visits a task twice, the task joins the neighbourhood of
// every task between the two visits, so that the pricer's ng rule forbids that cycle; the routes the grown
// neighbourhoods forbid then leave the master. Neighbourhoods only grow, so every bound priced over them
// stays a relaxation of the elementary routes.

#include <cstddef>
#include <vector>

namespace rescueplan::exact::detail {

// Neighbourhoods as the pricer takes them: by position in `eligible`, each a list of (0-based) tasks, the
// position's own task first.
using Neighbourhoods = std::vector<std::vector<std::size_t>>;

// Whether the route visits each of its tasks once (an ng-route may repeat one).
bool elementary(const std::vector<std::size_t>& route);

// By task (of n), its position in `eligible`, or -1.
std::vector<int> eligible_places(const std::vector<std::size_t>& eligible, std::size_t n);

// Adds the route's cycles to `hoods`, none beyond `cap` tasks (a cycle for which some neighbourhood is full
// is left alone). Returns how many tasks were added. A route with a task outside `eligible` is left alone.
std::size_t forbid_cycles(Neighbourhoods& hoods, const std::vector<int>& place, const std::vector<std::size_t>& route,
                          std::size_t cap);

// Whether the forward ng rule allows the route: no task revisited while it is in the route's ng-memory
// (the task itself, then at each visit what the visited task's neighbourhood keeps of it).
bool ng_route_allowed(const Neighbourhoods& hoods, const std::vector<int>& place, const std::vector<std::size_t>& route);

}  // namespace rescueplan::exact::detail
