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
                  std::size_t j, double limit = no_limit) const {
    return change<false>(s, ce, ru, i, rv, j, limit);
  }
  void apply(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const {
    make(s, ru, i, rv, j, false);
  }
  // The reversed form, same arguments.
  double evaluate_reversed(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                           std::size_t rv, std::size_t j, double limit = no_limit) const {
    return change<true>(s, ce, ru, i, rv, j, limit);
  }
  void apply_reversed(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j) const {
    make(s, ru, i, rv, j, true);
  }

 private:
  // A template, so that each form is compiled without the other's branches: with the form a run-time flag
  // the X-n401 search took 2.5 % more CPU.
  template <bool reversed>
  double change(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i, std::size_t rv,
                std::size_t j, double limit) const;
  void make(SearchSolution& s, std::size_t ru, std::size_t i, std::size_t rv, std::size_t j, bool reversed) const;

  mutable std::vector<std::size_t> ta_, tb_;  // apply's routes, kept so that their storage is reused
};

// Inline: the local search evaluates millions of moves, almost all rejected, and a call with this many
// arguments cost about as much as the evaluation's own arithmetic.

template <bool reversed>
inline double TwoOptStar::change(const SearchSolution& s, const CostEvaluator& ce, std::size_t ru, std::size_t i,
                                 std::size_t rv, std::size_t j, double limit) const {
  if (ru == rv) return 0.0;
  const SearchRoute& a = s.route(ru);
  const SearchRoute& b = s.route(rv);
  const std::size_t la = a.nodes.size() - 1, lb = b.nodes.size() - 1;  // index of the closing base
  const DistanceMatrix& ma = a.matrix();
  const DistanceMatrix& mb = b.matrix();
  RouteStats sa, sb;
  if constexpr (reversed) {  // ru: a's head, then b's head backwards; rv: a's tail backwards, then b's tail
    sa.length_m = a.fwd[i] + ma(a.nodes[i], b.nodes[j]) + b.segment_length(0, j, ma, true);
    sb.length_m = a.segment_length(i + 1, la, mb, true) + mb(a.nodes[i + 1], b.nodes[j + 1]) +
                  b.segment_length(j + 1, lb, mb, false);
  } else {  // the tails exchanged
    sa.length_m = a.fwd[i] + ma(a.nodes[i], b.nodes[j + 1]) + b.segment_length(j + 1, lb, ma, false);
    sb.length_m = b.fwd[j] + mb(b.nodes[j], a.nodes[i + 1]) + a.segment_length(i + 1, la, mb, false);
  }
  // Most moves are settled by their lengths alone, before the loads are summed.
  if (const double bound = s.settling_bound(ce, limit, ru, sa.length_m, rv, sb.length_m); !std::isnan(bound)) return bound;
  // Route ru keeps a's head and takes b's head (reversed form) or b's tail; rv has the other two parts.
  const double b_head_load = b.load[j], b_tail_load = b.segment_load(j + 1, lb);
  const double b_head_service = b.service[j], b_tail_service = b.segment_service(j + 1, lb);
  sa.load_kg = a.load[i] + (reversed ? b_head_load : b_tail_load);
  sb.load_kg = a.segment_load(i + 1, la) + (reversed ? b_tail_load : b_head_load);
  sa.service_s = a.service[i] + (reversed ? b_head_service : b_tail_service);
  sb.service_s = a.segment_service(i + 1, la) + (reversed ? b_tail_service : b_head_service);
  return s.delta(ce, ru, sa, rv, sb);  // the bound above did not settle it
}

}  // namespace rescueplan::heuristics::memetic
