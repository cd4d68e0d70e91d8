#pragma once
// SWAP* (Vidal 2022, "Hybrid genetic search for the CVRP: open-source implementation and SWAP* neighborhood",
// Computers & Operations Research 140): task u of route A and task v of route B change routes, each going to
// its cheapest position in the other route with the other task removed, which need not be where the other
// task was. A plain swap (swap_tasks.h) or relocate cannot reach such an exchange when both halves alone
// overload a route. The cheapest position of x in route R without task y is among the three cheapest
// insertions of x into R as it stands (y spoils at most two of them, its two edges) or y's own place, so
// each (task, route) keeps its three cheapest insertions, computed once and kept until the route changes,
// and a pair (u, v) is then priced in O(1). Moving u (or v) alone to its cheapest position in the other
// route is priced as well, as HGS-CVRP does.
//
// Every route's cost in the paper model grows with its length alone (duration, range excess), so the
// cheapest position by length is the cheapest by the penalised cost, whatever the objective; each pair is
// priced by SearchSolution::delta, so payload, range and makespan count exactly. Under the mission model
// (sorties, deadlines, arrival-weighted latency) a route's cost is not a function of its length, and the
// local search does not call SWAP* there (local_search.h).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "heuristics/memetic/circle_sector.h"
#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

inline constexpr std::size_t no_position = std::numeric_limits<std::size_t>::max();

struct SwapStarMove {
  double delta = std::numeric_limits<double>::infinity();  // estimated change of cost (+infinity: no move)
  std::size_t route_a = no_route, route_b = no_route;
  std::size_t i = 0;  // position of the task that leaves route_a (0: none leaves)
  std::size_t j = 0;  // position of the task that leaves route_b (0: none leaves)
  // Route_a's task goes into route_b after the node at this position of route_b as it stands (never j: that
  // task leaves; j - 1 puts it in j's place); no_position when none moves. Likewise into route_a.
  std::size_t into_b_after = no_position;
  std::size_t into_a_after = no_position;
  bool found() const { return into_b_after != no_position || into_a_after != no_position; }
};

class SwapStar {
 public:
  // `version_*`: a number that changes whenever the route changes (the local search's clock of its last
  // change). A route's sector and its tasks' insertions into it are recomputed only when it changed.
  bool sectors_overlap(const SearchSolution& s, std::size_t ra, std::int64_t version_a, std::size_t rb,
                       std::int64_t version_b);
  // The cheapest SWAP* or one-sided move between two different non-empty routes, by its estimated change.
  SwapStarMove best(const SearchSolution& s, const CostEvaluator& ce, std::size_t ra, std::int64_t version_a,
                    std::size_t rb, std::int64_t version_b);
  // The change of cost of `m` from the two new routes summed from scratch, as set_route will sum them: what
  // decides whether the move is applied, so that a slip of the O(1) estimate can never worsen the cost.
  static double exact_delta(const SearchSolution& s, const CostEvaluator& ce, const SwapStarMove& m);
  static void apply(SearchSolution& s, const SwapStarMove& m);
  // The tasks of route_a and route_b after the move.
  static std::vector<std::size_t> tasks_after(const SearchSolution& s, const SwapStarMove& m, bool route_a);

 private:
  // The three cheapest insertions of one task into one route, cheapest first (after: no_position when the
  // route has fewer positions or the rest are unreachable).
  struct ThreeBest {
    double cost[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
    std::size_t after[3] = {no_position, no_position, no_position};
    void add(double c, std::size_t position);
  };
  struct RouteCache {
    std::int64_t version = -1;
    CircleSector sector{0};
    // Per task node of another route. A map rather than a vehicles x tasks table: only the tasks of routes
    // whose sectors overlap this one's are ever looked up, and memory stays linear in the tasks paired.
    std::unordered_map<std::size_t, ThreeBest> insertions;
  };
  RouteCache& cache(const SearchSolution& s, std::size_t r, std::int64_t version);
  const ThreeBest& insertions(const SearchSolution& s, RouteCache& c, std::size_t r, std::size_t node);

  std::vector<RouteCache> routes_;
  std::vector<const ThreeBest*> of_a_, of_b_;  // scratch: per task of route a, its insertions into b; and back
  std::vector<double> rem_a_, rem_b_;            // scratch: per task, the change of length of removing it
};

}  // namespace rescueplan::heuristics::memetic
