#include "heuristics/memetic/local_search.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "heuristics/memetic/or_opt.h"
#include "heuristics/memetic/relocate.h"
#include "heuristics/memetic/resequence_route.h"
#include "heuristics/memetic/swap_tasks.h"
#include "heuristics/memetic/transfer_task.h"
#include "heuristics/memetic/two_opt.h"
#include "heuristics/memetic/two_opt_star.h"

namespace rescueplan::heuristics::memetic {

namespace {

class Search {
 public:
  Search(SearchSolution& s, const CostEvaluator& ce, const LocalSearchOptions& o, const Termination& stop,
         const Progress& progress)
      : s_(s), ce_(ce), o_(o), stop_(stop), progress_(progress) {}

  // Asks the termination condition (only when it can ever hold: a clock read is not free).
  bool should_stop() {
    if (!stop_.never() && stop_(progress_)) stats.stopped = true;
    return stats.stopped;
  }

  // One improving move involving task u and its neighbour v, applied; false when none.
  bool try_pair(std::size_t u, std::size_t v) {
    std::size_t ru = s_.route_of(u), i = s_.position_of(u), rv = s_.route_of(v), j = s_.position_of(v);
    if (accept(relocate_.evaluate(s_, ce_, ru, i, rv, j))) return relocate_.apply(s_, ru, i, rv, j), true;
    if (accept(relocate_.evaluate(s_, ce_, ru, i, rv, j - 1))) return relocate_.apply(s_, ru, i, rv, j - 1), true;
    if (accept(swap_.evaluate(s_, ce_, ru, i, rv, j))) return swap_.apply(s_, ru, i, rv, j), true;
    for (std::size_t len : {std::size_t{2}, std::size_t{3}})
      for (bool rev : {false, true})
        if (OrOpt::valid(s_, ru, i, len, rv, j) && accept(oropt_.evaluate(s_, ce_, ru, i, len, rv, j, rev)))
          return oropt_.apply(s_, ru, i, len, rv, j, rev), true;
    if (ru == rv) {
      if (i < j && accept(two_opt_.evaluate(s_, ce_, ru, i + 1, j))) return two_opt_.apply(s_, ru, i + 1, j), true;
      if (j < i && accept(two_opt_.evaluate(s_, ce_, ru, j + 1, i))) return two_opt_.apply(s_, ru, j + 1, i), true;
    } else {
      // u followed by v's successor; v followed by u's successor (or u's predecessor followed by v).
      if (accept(two_opt_star_.evaluate(s_, ce_, ru, i, rv, j))) return two_opt_star_.apply(s_, ru, i, rv, j), true;
      if (accept(two_opt_star_.evaluate(s_, ce_, ru, i - 1, rv, j - 1)))
        return two_opt_star_.apply(s_, ru, i - 1, rv, j - 1), true;
    }
    return false;
  }

  // Hand u to another kind's routes, or open an empty vehicle of any type.
  bool try_transfer(std::size_t u) {
    const std::size_t ru = s_.route_of(u), i = s_.position_of(u);
    const std::size_t kind_type = s_.route(ru).profile->type;
    const auto kind = s_.route(ru).profile->matrix;
    std::vector<bool> empty_tried(s_.data().num_types(), false);
    for (std::size_t r = 0; r < s_.num_routes(); ++r) {
      if (r == ru) continue;
      const SearchRoute& route = s_.route(r);
      if (route.empty()) {
        if (empty_tried[route.profile->type]) continue;
        empty_tried[route.profile->type] = true;
      } else if (route.profile->matrix == kind && route.profile->type == kind_type) {
        continue;  // same type: the granular moves cover it
      }
      if (accept(transfer_.evaluate(s_, ce_, ru, i, r))) return transfer_.apply(s_, ru, i, r), true;
    }
    return false;
  }

  bool resequence() {
    bool any = false;
    for (std::size_t r = 0; r < s_.num_routes() && !should_stop(); ++r) {
      const std::size_t k = s_.route(r).size();
      if (k < 3 || k > static_cast<std::size_t>(o_.held_karp_max_tasks)) continue;
      if (accept(reseq_.evaluate(s_, ce_, r))) {
        reseq_.apply(s_, r);
        any = true;
      }
    }
    return any;
  }

  bool accept(double delta) {
    ++stats.evaluations;
    const double scale = std::abs(s_.cost(ce_));  // +infinity while a route has an unreachable leg
    if (delta < -improvement_tolerance * (std::isfinite(scale) ? std::max(1.0, scale) : 1.0)) {
      ++stats.moves;
      return true;
    }
    return false;
  }

  LocalSearchStats stats;

 private:
  SearchSolution& s_;
  const CostEvaluator& ce_;
  const LocalSearchOptions& o_;
  const Termination& stop_;
  const Progress& progress_;
  Relocate relocate_;
  SwapTasks swap_;
  OrOpt oropt_;
  TwoOpt two_opt_;
  TwoOptStar two_opt_star_;
  TransferTask transfer_;
  ResequenceRoute reseq_;
};

}  // namespace

LocalSearchStats local_search(SearchSolution& s, const CostEvaluator& ce, const LocalSearchOptions& options, Rng& rng,
                              const Termination& stop, const Progress& progress) {
  Search search(s, ce, options, stop, progress);
  const std::size_t n = s.data().num_tasks();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{1});
  rng.shuffle(order);
  std::vector<std::vector<std::size_t>> neighbours(n + 1);
  for (std::size_t u = 1; u <= n; ++u) {
    neighbours[u] = s.data().neighbours(u);
    rng.shuffle(neighbours[u]);
  }
  for (bool improved = true; improved && !search.stats.stopped;) {
    improved = false;
    for (std::size_t u : order) {
      if (search.should_stop()) break;
      for (std::size_t v : neighbours[u])
        if (search.try_pair(u, v)) improved = true;
      if (search.try_transfer(u)) improved = true;
    }
    if (!improved && !search.stats.stopped && search.resequence()) improved = true;
  }
  return search.stats;
}

}  // namespace rescueplan::heuristics::memetic
