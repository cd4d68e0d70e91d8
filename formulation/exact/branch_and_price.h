#pragma once
// Proven optima beyond the subset DP by branch-and-price on the set-partitioning master of column
// generation (column_generation.h): at each node the master's LP is solved by column generation with the
// labelling pricer, strengthened by rounded capacity cuts (capacity_cuts.h), and the node is branched on the
// number of routes of a vehicle type or on an arc of a type, best bound first. A restricted master solved as
// an integer program by CBC over the columns found gives plans early. Where a node's bound comes within a
// small gap of the best plan, every route a cheaper plan could use is listed (route_enumeration.h) and CBC
// solves the node over them. What is proven, and why the bound stays valid when a limit cuts the search:
// docs/exact.md, "Branch-and-price".

#include <cstddef>
#include <limits>
#include <string>

#include "formulation/assignment.h"
#include "formulation/instance.h"
#include "formulation/objective.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::exact {

struct BranchAndPriceOptions {
  double time_limit_s = 60.0;  // wall time; the best plan and the bound proven by then are returned
  std::size_t max_nodes = 0;   // 0: no limit
  std::size_t ng_size = 8;     // ng-neighbourhoods of the pricer (1..32)
  // Dynamic ng-neighbourhoods (Roberti and Mingozzi): at a converged node whose LP uses routes with cycles,
  // each cycle's task joins the neighbourhoods of the tasks inside the cycle, so that no route repeats it,
  // and the node is priced again. Neighbourhoods grow to at most this many tasks (ng_size..32; ng_size: off).
  std::size_t ng_max_size = 12;
  bool capacity_cuts = true;
  // Subset-row cuts on three tasks with limited memory (subset_row_cuts.h), separated when no capacity cut
  // is violated, up to max_subset_row_cuts (at most 128) in all and only up to 100 tasks. They lift the
  // bound where routes split in pairs, and slow the pricer (weaker dominance).
  bool subset_row_cuts = true;
  std::size_t max_subset_row_cuts = 64;
  std::size_t cuts_per_round = 20;
  std::size_t cut_rounds_root = 40;  // separation rounds at the root
  std::size_t cut_rounds_node = 5;   // and at every other node
  // CBC on the restricted master (its columns as binaries), at the root and every 100 nodes, for at most this
  // many CBC nodes (0: off). A node limit, not a clock, so that the same run finds the same plans.
  int primal_heuristic_nodes = 100;
  // Route enumeration (route_enumeration.h): at a converged node within a small gap of the best plan, every
  // route a cheaper plan could use is listed, and CBC solves the node over them instead of branching. An
  // attempt gives up beyond these many routes or labels; the next is made only where the gap is smaller.
  bool route_enumeration = true;
  std::size_t max_enumerated_routes = 200'000;
  std::size_t max_enumeration_labels = 6'000'000;

  std::string invalid_reason() const;  // empty when valid
};

struct BranchAndPriceResult {
  // `optimal` with a proven-optimal plan; `timeout` with the best plan found (if any, else no routes) when
  // a limit ended the search first; `infeasible` when no plan exists (a task no type can serve).
  SolveResult solve;
  // Valid lower bound on the optimum: the least bound of the nodes still open (or the optimum). -infinity
  // when the root was not priced exactly within the limit.
  double bound = -std::numeric_limits<double>::infinity();
  double root_bound = -std::numeric_limits<double>::infinity();           // root, with its cuts
  double root_bound_without_cuts = -std::numeric_limits<double>::infinity();
  std::size_t nodes = 0;      // solved
  std::size_t open_nodes = 0;  // left when the search stopped
  std::size_t cuts = 0;             // of both kinds
  std::size_t subset_row_cuts = 0;
  std::size_t columns = 0;
  std::size_t enumerations = 0;        // attempts
  std::size_t enumerated_nodes = 0;    // nodes solved over their enumerated routes
  std::size_t enumerated_routes = 0;   // the most routes of a complete enumeration
  std::size_t ng_growths = 0;          // tasks added to ng-neighbourhoods
  bool integral_costs = false;  // every route costs a whole number: bounds were rounded up

  std::string summary() const;  // one line
};

// Empty when branch-and-price can prove optima for this instance and objective, else why not: it minimises
// total distance; its routes are timed from 0, which the deadlines of a second sortie or of a vehicle ready
// later would not be.
std::string branch_and_price_unsupported(const Instance& instance, Objective objective);

// Throws std::invalid_argument for invalid options or an unsupported instance. `start`, when given and
// feasible (as assignment_cost measures it), is the first incumbent: its sorties join the master as
// columns, it prunes from the root on, and the plan returned is never longer. It changes no bound.
BranchAndPriceResult solve_branch_and_price(const Instance& instance, const TravelMatrices& travel,
                                            const BranchAndPriceOptions& options, const Assignment* start = nullptr);

}  // namespace rescueplan::exact
