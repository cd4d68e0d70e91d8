#pragma once
// The mutable solution the memetic local search edits: one route per vehicle of the
// instance, with prefix sums (forward and backward length, load, service) so that moves are evaluated in
// O(1) by the route's own matrix, and the three longest durations so that the makespan after a move on one
// or two routes is known in O(1). Under the mission model each route also caches its mission score
// (mission_route.h), the totals come from those, and the O(1) deltas do not apply (local_search.cpp
// re-scores the changed routes instead). Converted to Routes (0-based task indices) at the end.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "heuristics/memetic/cost_evaluator.h"
#include "heuristics/memetic/mission_route.h"
#include "heuristics/memetic/search_data.h"
#include "heuristics/routes.h"

namespace rescueplan::heuristics::memetic {

inline constexpr std::size_t no_route = std::numeric_limits<std::size_t>::max();
// The `limit` of an evaluation that must return the exact change.
inline constexpr double no_limit = std::numeric_limits<double>::infinity();

struct SearchRoute {
  std::size_t vehicle = 0;
  const VehicleProfile* profile = nullptr;
  std::vector<std::size_t> nodes;  // 0, task nodes..., 0
  std::vector<double> fwd;         // fwd[k]: length of nodes[0] -> ... -> nodes[k]
  std::vector<double> bwd;         // bwd[k]: length of nodes[k] -> ... -> nodes[0] (the reverse direction)
  // edge[k]: matrix()(nodes[k], nodes[k + 1]), the very number the moves would read from the matrix, read
  // from this short array instead of from the n x n matrix (8 MB at 1,000 tasks, far beyond the caches).
  std::vector<double> edge;
  std::vector<double> load;        // load[k]: demand of nodes[0..k]
  std::vector<double> service;     // service[k]: service time of nodes[0..k]
  MissionRouteScore mission;       // under the mission model only (SearchData::mission)

  std::size_t size() const { return nodes.size() - 2; }  // tasks
  bool empty() const { return nodes.size() == 2; }
  const DistanceMatrix& matrix() const { return *profile->matrix; }
  RouteStats stats() const { return {fwd.back(), load.back(), service.back()}; }
  double duration() const { return CostEvaluator::duration(stats(), *profile); }

  // Length of the edges inside nodes[a..b] (a <= b), traversed forward or reversed, by matrix m.
  // Inline: every Or-opt and 2-opt evaluation asks it twice.
  double segment_length(std::size_t a, std::size_t b, const DistanceMatrix& m, bool reversed) const {
    if (&m == profile->matrix) return reversed ? bwd[b] - bwd[a] : fwd[b] - fwd[a];
    double total = 0.0;
    for (std::size_t k = a; k < b; ++k) total += reversed ? m(nodes[k + 1], nodes[k]) : m(nodes[k], nodes[k + 1]);
    return total;
  }
  double segment_load(std::size_t a, std::size_t b) const { return load[b] - (a > 0 ? load[a - 1] : 0.0); }
  double segment_service(std::size_t a, std::size_t b) const { return service[b] - (a > 0 ? service[a - 1] : 0.0); }
};

class SearchSolution {
 public:
  // routes[v]: task nodes (not task indices) of vehicle v in order, without the base.
  SearchSolution(const SearchData& data, const std::vector<std::vector<std::size_t>>& routes);

  const SearchData& data() const { return *data_; }
  std::size_t num_routes() const { return routes_.size(); }
  const SearchRoute& route(std::size_t r) const { return routes_[r]; }
  // Route and position (index into nodes, 1..size) of a task node.
  std::size_t route_of(std::size_t node) const { return route_of_[node]; }
  std::size_t position_of(std::size_t node) const { return position_of_[node]; }

  // Replaces route r's tasks (nodes, without the base) and refreshes every cache.
  void set_route(std::size_t r, std::span<const std::size_t> tasks);
  std::vector<std::size_t> tasks_of(std::size_t r) const;
  void tasks_of(std::size_t r, std::vector<std::size_t>& out) const;  // into out, its storage reused

  // Under the mission model: the routes' best cuts (durations with turnarounds, distances of all sorties),
  // the excesses of mission_route.h, and the weighted latency (0 otherwise).
  double makespan() const { return top_[0].duration; }
  double total_distance() const { return total_distance_; }
  double load_excess() const { return load_excess_; }
  double range_excess() const { return range_excess_; }
  double latency() const { return latency_; }
  bool feasible() const { return load_excess_ <= 0.0 && range_excess_ <= 0.0; }
  double cost(const CostEvaluator& ce) const {
    return ce.cost(makespan(), total_distance_, ce.penalty(load_excess_, range_excess_), latency_);
  }
  // A move tried and undone: begin_trial(r1, r2) before changing routes r1 and r2 (may be equal) by
  // set_route, then undo_trial() to put both back with their caches, as they were, or end_trial() to keep
  // the change. The first set_route of a route in a trial moves its storage aside instead of overwriting
  // it, so that neither the trial nor its undoing copies a route.
  void begin_trial(std::size_t r1, std::size_t r2);
  void undo_trial();
  void end_trial() { trial_[0].route = trial_[1].route = no_route; }
  // The longest duration among routes other than r1 and r2 (0 when none).
  double max_duration_except(std::size_t r1, std::size_t r2) const;
  // Counts the changes of the three longest routes (which routes, how long): while it stands still,
  // max_duration_except is the same for every pair of routes.
  std::uint64_t longest_version() const { return longest_version_; }

  // Change of cost when route r1 takes stats s1 and route r2 (no_route: none; r2 != r1) takes s2.
  // +infinity when a new route is unreachable. The paper model's (under the mission model the local search
  // re-scores the changed routes instead).
  double delta(const CostEvaluator& ce, std::size_t r1, const RouteStats& s1, std::size_t r2 = no_route,
               const RouteStats& s2 = {}) const;
  // delta(ce, r1, s1, r2, s2) when that may be below `limit`; otherwise possibly a lower bound of it that is
  // above `limit` instead. A search that only asks "is the change below my threshold?" therefore decides
  // every move as with delta(), and most moves are settled by the bound, which needs no division, no limit
  // test and no makespan update (the bulk of a move's cost here; docs/heuristics.md, "Memetic").
  double delta(const CostEvaluator& ce, double limit, std::size_t r1, const RouteStats& s1,
               std::size_t r2 = no_route, const RouteStats& s2 = {}) const {
    if (const double bound = settling_bound(ce, limit, r1, s1.length_m, r2, s2.length_m); !std::isnan(bound)) return bound;
    return delta(ce, r1, s1, r2, s2);
  }
  // The bound of delta(ce, limit, ...) from the routes' new lengths alone, when it settles the move (it is
  // then above `limit`, and so is delta()); NaN when it does not, or under another objective than distance.
  // An operator asks it before it sums loads and service for the exact change: most moves end here.
  double settling_bound(const CostEvaluator& ce, double limit, std::size_t r1, double length1,
                        std::size_t r2 = no_route, double length2 = 0.0) const {
    if (ce.objective() != Objective::distance) return std::numeric_limits<double>::quiet_NaN();
    const Part& p1 = parts_[r1];
    double change = length1 - p1.distance;
    double scale = length1 + p1.distance;
    double paid = ce.penalty(p1.load_excess, p1.range_excess);
    if (r2 != no_route) {
      const Part& p2 = parts_[r2];
      change += length2 - p2.distance;
      scale += length2 + p2.distance;
      paid += ce.penalty(p2.load_excess, p2.range_excess);
    }
    const double tie = ce.tie_weight() * makespan();
    const double bound = change - tie - paid;
    return surely_not_below(bound, limit, scale + tie + paid) ? bound : std::numeric_limits<double>::quiet_NaN();
  }

  // delta() for many moves on the same two routes (r2 may be no_route), with what does not depend on the
  // move read once: SWAP* prices every exchange between two routes, thousands per pair at 1,000 tasks.
  // The same arithmetic as delta(), which is computed by it, so the same numbers bit for bit.
  class PairDelta {
   public:
    PairDelta(const SearchSolution& s, const CostEvaluator& ce, std::size_t r1, std::size_t r2);
    // delta(ce, r1, s1, r2, s2).
    double exact(const RouteStats& s1, const RouteStats& s2) const;
    // delta(ce, limit, r1, s1, r2, s2): exact(), or a bound above `limit` when it is surely not below it.
    double operator()(double limit, const RouteStats& s1, const RouteStats& s2) const {
      if (distance_objective_) {
        double change = s1.length_m - o1_distance_;
        double scale = s1.length_m + o1_distance_;
        if (p2_) {
          change += s2.length_m - o2_distance_;
          scale += s2.length_m + o2_distance_;
        }
        if (const double bound = change - tie_ - paid_; surely_not_below(bound, limit, scale + tie_ + paid_)) return bound;
      }
      return exact(s1, s2);
    }

   private:
    const CostEvaluator* ce_;
    const VehicleProfile* p1_;
    const VehicleProfile* p2_;  // nullptr: no second route
    double o1_distance_, o1_load_, o1_range_, o2_distance_ = 0.0, o2_load_ = 0.0, o2_range_ = 0.0;
    double others_, makespan_, tie_, paid_;
    bool distance_objective_;
  };

 private:
  // Under the distance objective, cost = distance + tie x makespan + penalties: no new route pays less than
  // no penalty, and no makespan is below zero, so a move's change is at least its change of length less the
  // penalties its routes pay now and the tie-break's whole makespan: `bound`. It settles the move when above
  // `limit` by a margin (4,500 ulps of `magnitude`, the sum of every magnitude in either sum) that covers the
  // rounding of both, so that delta() is not below `limit` either. An infinite or NaN term never passes.
  static bool surely_not_below(double bound, double limit, double magnitude) {
    return bound > limit + 1e-12 * magnitude;
  }

 public:
  // 0-based task indices per vehicle: the heuristics' Routes.
  Routes to_routes() const;
  // Task nodes in route order, routes by the polar angle of their barycentre around the base (ties in vehicle
  // order): the giant tour the crossover works on.
  std::vector<std::size_t> giant_tour() const;

 private:
  struct Top {
    double duration = 0.0;
    std::size_t route = no_route;
  };
  // One route's share of the totals.
  struct Part {
    double distance = 0.0, load_excess = 0.0, range_excess = 0.0, latency = 0.0, duration = 0.0;
  };
  Part part_of(std::size_t r) const;
  // Every total and the three longest routes from scratch: O(routes).
  void refresh_totals();
  // Route r changed: the totals by the change of its part, the longest routes by a scan only when one of
  // them got shorter. A set_route used to rescan all routes, which at 480 vehicles was most of a move's cost.
  void update_totals(std::size_t r);

  const SearchData* data_;
  std::vector<SearchRoute> routes_;
  std::vector<std::size_t> route_of_, position_of_;
  std::vector<Part> parts_;
  std::size_t updates_ = 0;
  int over_load_ = 0, over_range_ = 0;  // routes over payload, over range  // since the last full refresh, which bounds the rounding of the running sums
  std::array<Top, 3> top_{};
  double total_distance_ = 0.0, load_excess_ = 0.0, range_excess_ = 0.0, latency_ = 0.0;
  std::uint64_t longest_version_ = 0;
  std::vector<std::size_t> nodes_scratch_;  // set_route's
  // The routes of the trial under way (no_route: none), and their storage before it once moved aside.
  struct Trial {
    std::size_t route = no_route;
    bool moved = false;
    SearchRoute before;
  };
  std::array<Trial, 2> trial_;
};

}  // namespace rescueplan::heuristics::memetic
