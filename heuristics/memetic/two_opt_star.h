#pragma once
// 2-opt* between two routes (ru != rv, of any kinds): route ru keeps its positions 0..i and continues with
// the tail of rv after position j; route rv keeps 0..j and continues with the tail of ru after i.
// i in 0..size(ru), j in 0..size(rv); a tail moved to a route of the other kind is measured by that kind's matrix.
//
// The reversed form (HGS-CVRP's other 2-opt*) joins the task at i to the task at j instead: route ru keeps
// 0..i and continues with rv's head j..1 reversed, back to the base; route rv leaves the base into ru's tail
// reversed (its last task first, down to i + 1) and continues with its own tail after j. Without it the
// search from a random tour ended 1.4 % longer on X-n1001 than HGS-CVRP's, which ends as ours did when its
// reversed form is switched off (docs/BENCHMARKS.md, "The reversed 2-opt*").

#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

class TwoOptStar {
 public:
  // Change of cost; when it is not below `limit`, any value not below it may be returned instead.
  double evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i, std::size_t rv,
                  std::size_t j, double limit = no_limit) const;
  void apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const;
  // The reversed form, same arguments.
  double evaluate_reversed(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                           std::size_t rv, std::size_t j, double limit = no_limit) const;
  void apply_reversed(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const;

 private:
  mutable std::vector<std::size_t> ta_, tb_;  // apply's routes, kept so that their storage is reused
};

// Inline: the local search evaluates millions of moves, almost all rejected, and a call with this many
// arguments cost about as much as the evaluation's own arithmetic.

inline double TwoOptStar::evaluate(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                            std::size_t rv, std::size_t j, double limit) const {
  if (ru == rv) return 0.0;
  const SearchRoute& a = s.route(ru);
  const SearchRoute& b = s.route(rv);
  const std::size_t la = a.nodes.size() - 1, lb = b.nodes.size() - 1;  // index of the closing base
  const DistanceMatrix& ma = a.matrix();
  const DistanceMatrix& mb = b.matrix();
  RouteStats sa, sb;
  sa.length_m = a.fwd[i] + ma(a.nodes[i], b.nodes[j + 1]) + b.segment_length(j + 1, lb, ma, false);
  sb.length_m = b.fwd[j] + mb(b.nodes[j], a.nodes[i + 1]) + a.segment_length(i + 1, la, mb, false);
  // Most moves are settled by their lengths alone, before the loads are summed.
  if (const double bound = s.settling_bound(ce, limit, ru, sa.length_m, rv, sb.length_m); !std::isnan(bound)) return bound;
  sa.load_kg = a.load[i] + b.segment_load(j + 1, lb);
  sb.load_kg = b.load[j] + a.segment_load(i + 1, la);
  sa.service_s = a.service[i] + b.segment_service(j + 1, lb);
  sb.service_s = b.service[j] + a.segment_service(i + 1, la);
  return s.delta(ce, ru, sa, rv, sb);  // the bound above did not settle it
}

inline double TwoOptStar::evaluate_reversed(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru,
                                           std::size_t i, std::size_t rv, std::size_t j, double limit) const {
  if (ru == rv) return 0.0;
  const SearchRoute& a = s.route(ru);
  const SearchRoute& b = s.route(rv);
  const std::size_t la = a.nodes.size() - 1, lb = b.nodes.size() - 1;  // index of the closing base
  const DistanceMatrix& ma = a.matrix();
  const DistanceMatrix& mb = b.matrix();
  RouteStats sa, sb;
  sa.length_m = a.fwd[i] + ma(a.nodes[i], b.nodes[j]) + b.segment_length(0, j, ma, true);
  sb.length_m = a.segment_length(i + 1, la, mb, true) + mb(a.nodes[i + 1], b.nodes[j + 1]) + b.segment_length(j + 1, lb, mb, false);
  if (const double bound = s.settling_bound(ce, limit, ru, sa.length_m, rv, sb.length_m); !std::isnan(bound)) return bound;
  sa.load_kg = a.load[i] + b.load[j];
  sb.load_kg = a.segment_load(i + 1, la) + b.segment_load(j + 1, lb);
  sa.service_s = a.service[i] + b.service[j];
  sb.service_s = a.segment_service(i + 1, la) + b.segment_service(j + 1, lb);
  return s.delta(ce, ru, sa, rv, sb);
}

}  // namespace rescueplan::heuristics::memetic
