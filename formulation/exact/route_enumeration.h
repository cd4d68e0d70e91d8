#pragma once
// Internal to branch-and-price: every elementary route whose reduced cost is within a threshold (Baldacci,
// Christofides and Mingozzi 2008; Contardo and Martinelli 2014). When a node's bound is close to the best
// plan known, a route of any cheaper plan has a reduced cost of at most the gap between the two (with the
// node's duals; docs/exact.md, "Route enumeration"), and there are often few such routes: the node is then
// solved exactly by an integer program over them instead of by branching.
//
// The search labels elementary paths forward, keyed by (visited set, last task). A path is dropped when its
// reduced cost plus a completion bound passes the threshold; the bound is the least reduced cost of a
// q-route home (revisits allowed, the payload left the only resource, demands rounded down to units of the
// payload), which no elementary completion can beat. Of two paths with the same set and end, the one no
// cheaper, no shorter, no later and no lower in reduced cost (subset-row charges included) is dropped: any
// route it would lead to is matched by one of the other, as cheap and as feasible. So for every task set
// that some route within the threshold serves, the result holds one such route of least cost.

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "formulation/exact/labelling_pricer.h"

namespace rescueplan::exact::detail {

struct EnumerationLimits {
  double threshold = 0.0;  // routes with a reduced cost at most this
  std::size_t max_routes = 200'000;   // beyond it the enumeration gives up
  std::size_t max_labels = 4'000'000;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

struct EnumerationResult {
  // By task set, in the order found: a route within the threshold of least cost (its length) among those
  // that serve that set. Complete only when `complete`.
  std::vector<RouteColumn> routes;
  bool complete = false;  // false: a limit ended it, and `routes` proves nothing
  std::size_t labels = 0;
};

// Empty when the enumeration handles the problem, else why not: one sortie per column, routes costing their
// length, at most 64 eligible tasks, a finite payload and a positive demand for every task (the payload is
// what bounds the paths).
std::string enumeration_unsupported(const PricingProblem& problem);

// Reduced costs as the labelling pricer counts them: the arcs' lengths less the duals of the tasks entered
// (`duals`, one per task), the problem's arc penalties, and its subset-row cuts' charges.
EnumerationResult enumerate_routes(const PricingProblem& problem, const std::vector<double>& duals,
                                   const EnumerationLimits& limits);

}  // namespace rescueplan::exact::detail
