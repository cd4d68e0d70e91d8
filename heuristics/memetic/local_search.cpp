#include "heuristics/memetic/local_search.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "heuristics/memetic/or_opt.h"
#include "heuristics/memetic/relocate.h"
#include "heuristics/memetic/resequence_route.h"
#include "heuristics/memetic/swap_star.h"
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
      : s_(s), ce_(ce), o_(o), stop_(stop), progress_(progress), changed_at_(s.num_routes(), 0),
        resequenced_at_(s.num_routes(), -1), swap_star_at_(s.num_routes(), -1),
        swap_star_longest_(s.num_routes(), 0), threshold_(threshold(s.cost(ce))) {}

  // Moves applied so far (a clock), and whether routes r1 and r2 are unchanged since clock value t.
  std::int64_t clock() const { return clock_; }
  bool unchanged_since(std::size_t r1, std::size_t r2, std::int64_t t) const {
    return changed_at_[r1] <= t && changed_at_[r2] <= t;
  }

  // Asks the termination condition (only when it can ever hold: a clock read is not free).
  bool should_stop() {
    if (!stop_.never() && stop_(progress_)) stats.stopped = true;
    return stats.stopped;
  }

  // One improving move involving task u and its neighbour v, applied; false when none. In the paper model,
  // as HGS-CVRP does, u (or u and its successor, either way round) goes after v, and before v only where v
  // is first in its route (after the base): "before v" is "after v's predecessor", which u's search reaches
  // when that predecessor is among u's neighbours. Trying u before every v, and a third task in the or-opt,
  // cost a sixth to a fifth of the CPU per offspring on the X set for gaps within the seeds' spread. The
  // mission model keeps both: there the narrower search was worse at the same offspring count (mission-60,
  // replanning mission-15; docs/BENCHMARKS.md, "HGS's pair moves only").
  bool try_pair(std::size_t u, std::size_t v) {
    std::size_t ru = s_.route_of(u), i = s_.position_of(u), rv = s_.route_of(v), j = s_.position_of(v);
    const bool wide = s_.data().mission();
    if (attempt(ru, rv, [&] { return relocate_.evaluate(s_, ce_, ru, i, rv, j, threshold_); },
                [&] { relocate_.apply(s_, ru, i, rv, j); }))
      return true;
    if ((wide || j == 1) &&
        attempt(ru, rv, [&] { return relocate_.evaluate(s_, ce_, ru, i, rv, j - 1, threshold_); },
                [&] { relocate_.apply(s_, ru, i, rv, j - 1); }))
      return true;
    if (attempt(ru, rv, [&] { return swap_.evaluate(s_, ce_, ru, i, rv, j, threshold_); }, [&] { swap_.apply(s_, ru, i, rv, j); }))
      return true;
    for (std::size_t len : {std::size_t{2}, std::size_t{3}}) {
      if (len == 3 && !wide) break;
      if (!OrOpt::valid(s_, ru, i, len, rv, j)) continue;  // once for both directions
      for (bool rev : {false, true})
        if (attempt(ru, rv, [&] { return oropt_.evaluate(s_, ce_, ru, i, len, rv, j, rev, threshold_); },
                    [&] { oropt_.apply(s_, ru, i, len, rv, j, rev); }))
          return true;
    }
    if (ru == rv) {
      if (i < j && attempt(ru, ru, [&] { return two_opt_.evaluate(s_, ce_, ru, i + 1, j, threshold_); },
                           [&] { two_opt_.apply(s_, ru, i + 1, j); }))
        return true;
      if (j < i && attempt(ru, ru, [&] { return two_opt_.evaluate(s_, ce_, ru, j + 1, i, threshold_); },
                           [&] { two_opt_.apply(s_, ru, j + 1, i); }))
        return true;
    } else {
      // u followed by v's successor; v followed by u's successor (or u's predecessor followed by v).
      if (attempt(ru, rv, [&] { return two_opt_star_.evaluate(s_, ce_, ru, i, rv, j, threshold_); },
                  [&] { two_opt_star_.apply(s_, ru, i, rv, j); }))
        return true;
      if (attempt(ru, rv, [&] { return two_opt_star_.evaluate(s_, ce_, ru, i - 1, rv, j - 1, threshold_); },
                  [&] { two_opt_star_.apply(s_, ru, i - 1, rv, j - 1); }))
        return true;
      // u followed by v, both heads reversed into one route and both tails into the other (two_opt_star.h).
      // The paper model's: its O(1) change is exact there; the mission model re-scores every try.
      if (!wide && attempt(ru, rv, [&] { return two_opt_star_.evaluate_reversed(s_, ce_, ru, i, rv, j, threshold_); },
                           [&] { two_opt_star_.apply_reversed(s_, ru, i, rv, j); }))
        return true;
      // Where v is first, both forms once more with v's predecessor, the base, in v's place (as HGS-CVRP
      // does): u ends its route and v's route leaves the base into u's tail, reversed or not, then runs on.
      if (!wide && j == 1) {
        if (attempt(ru, rv, [&] { return two_opt_star_.evaluate_reversed(s_, ce_, ru, i, rv, 0, threshold_); },
                    [&] { two_opt_star_.apply_reversed(s_, ru, i, rv, 0); }))
          return true;
        if (attempt(ru, rv, [&] { return two_opt_star_.evaluate(s_, ce_, ru, i, rv, 0, threshold_); },
                    [&] { two_opt_star_.apply(s_, ru, i, rv, 0); }))
          return true;
      }
    }
    return false;
  }

  // Hand u, at its best position, to a route of another type that serves one of u's granular neighbours, or
  // open an empty vehicle of any type. Granular like the pair moves: trying every route of another type made
  // each task's search linear in the tasks (1,000 tasks on 480 vehicles).
  bool try_transfer(std::size_t u, const std::vector<std::size_t>& neighbours) {
    const std::size_t ru = s_.route_of(u), i = s_.position_of(u);
    const std::size_t own_type = s_.route(ru).profile->type;
    candidates_.clear();
    for (std::size_t v : neighbours) {
      const std::size_t r = s_.route_of(v);
      if (r != ru && s_.route(r).profile->type != own_type) candidates_.push_back(r);
    }
    for (std::size_t k = 0; k < s_.data().num_types(); ++k)
      for (std::size_t v : s_.data().vehicles_of_type(k))
        if (s_.route(v).empty()) {
          candidates_.push_back(v);
          break;
        }
    std::sort(candidates_.begin(), candidates_.end());  // each route once, in route order (deterministic)
    candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
    for (std::size_t r : candidates_) {
      if (r == ru) continue;
      if (attempt(ru, r, [&] { return transfer_.evaluate(s_, ce_, ru, i, r, threshold_); }, [&] { transfer_.apply(s_, ru, i, r); }))
        return true;
    }
    return false;
  }

  // SWAP* between the pairs of non-empty routes (a before b in route index) whose sectors overlap, in the
  // given route order, skipping a pair when neither route changed since a's last try (and, under the
  // makespan objective, the longest routes stood still: a move's change depends on them), as HGS-CVRP does.
  bool swap_star(const std::vector<std::size_t>& order) {
    const bool watch_longest = ce_.objective() == Objective::makespan;
    bool any = false;
    for (std::size_t ra : order) {
      if (should_stop()) break;
      const std::int64_t last = swap_star_at_[ra];
      const bool skip = last >= 0 && (!watch_longest || swap_star_longest_[ra] == s_.longest_version());
      swap_star_at_[ra] = clock_;
      swap_star_longest_[ra] = s_.longest_version();
      for (std::size_t rb : order) {
        if (rb <= ra || s_.route(ra).empty() || s_.route(rb).empty()) continue;
        if (skip && std::max(changed_at_[ra], changed_at_[rb]) <= last) continue;
        if (!swap_star_.sectors_overlap(s_, ra, changed_at_[ra], rb, changed_at_[rb])) continue;
        const SwapStarMove m = swap_star_.best(s_, ce_, ra, changed_at_[ra], rb, changed_at_[rb]);
        // The estimate only picks the move; the sums from scratch decide.
        if (m.found() && attempt(ra, rb, [&] { return SwapStar::exact_delta(s_, ce_, m); },
                                 [&] { SwapStar::apply(s_, m); }))
          any = true;
      }
    }
    return any;
  }

  bool resequence() {
    bool any = false;
    for (std::size_t r = 0; r < s_.num_routes() && !should_stop(); ++r) {
      const std::size_t k = s_.route(r).size();
      if (k < 3 || k > static_cast<std::size_t>(o_.held_karp_max_tasks)) continue;
      // Only routes changed since their last try: a route whose order was optimal then still is.
      if (changed_at_[r] <= resequenced_at_[r]) continue;
      resequenced_at_[r] = clock_;
      if (attempt(r, r, [&] { return reseq_.evaluate(s_, ce_, r); }, [&] { reseq_.apply(s_, r); })) any = true;
    }
    return any;
  }

  // A move on routes r1 and r2 (may be equal): by its O(1) delta in the paper model, applied when it improves;
  // under the mission model applied, re-scored exactly (the changed routes' best cuts), and undone unless it
  // improves, since the sortie cut and the arrival-weighted cost of a route have no O(1) delta here.
  template <class Evaluate, class Apply>
  bool attempt(std::size_t r1, std::size_t r2, Evaluate evaluate, Apply apply) {
    if (!s_.data().mission()) {
      ++stats.evaluations;
      if (!(evaluate() < threshold_)) return false;
      ++stats.moves;
      apply();
      changed_at_[r1] = changed_at_[r2] = ++clock_;
      threshold_ = threshold(s_.cost(ce_));
      return true;
    }
    const double before = s_.cost(ce_);
    s_.begin_trial(r1, r2);  // the routes are moved aside, not copied: a copy was a good part of a try's cost
    apply();
    if (accept(s_.cost(ce_) - before, before)) {
      s_.end_trial();
      changed_at_[r1] = changed_at_[r2] = ++clock_;
      threshold_ = threshold(s_.cost(ce_));
      return true;
    }
    s_.undo_trial();
    return false;
  }

  bool accept(double delta, double cost) {
    ++stats.evaluations;
    if (delta < threshold(cost)) {
      ++stats.moves;
      return true;
    }
    return false;
  }
  // What a move's change must be below to be applied, at this cost.
  static double threshold(double cost) {
    const double scale = std::abs(cost);  // +infinity while a route has an unreachable leg
    return -improvement_tolerance * (std::isfinite(scale) ? std::max(1.0, scale) : 1.0);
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
  SwapStar swap_star_;
  std::int64_t clock_ = 0;
  std::vector<std::int64_t> changed_at_, resequenced_at_;  // per route: clock of its last change, last try
  std::vector<std::int64_t> swap_star_at_;                 // per route: clock of its last SWAP* try as route a
  std::vector<std::uint64_t> swap_star_longest_;           // ... and the longest routes' version then
  std::vector<std::size_t> candidates_;                    // try_transfer's routes
  // threshold(s_.cost(ce_)), kept as moves are applied (nothing else changes the cost here), so that a
  // move's evaluation need not sum the cost again, and passed to the evaluations as their limit: in the paper
  // model a move is applied only when its change is below it, and a change surely not below it need not be
  // computed exactly (SearchSolution::delta with a limit).
  double threshold_;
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
    // Nearest first, each list shuffled with probability 1 / its length, as HGS-CVRP does: a search that
    // tries the nearest neighbours first finds the good moves first; with every list shuffled every search
    // it took 1.85 times the CPU per offspring on X-n303, for a worse gap.
    if (!neighbours[u].empty() && rng.below(std::uint64_t{neighbours[u].size()}) == 0) rng.shuffle(neighbours[u]);
  }
  // As HGS-CVRP does, the pairs (u, v) whose two routes no move changed since u's last search are skipped:
  // their moves were all rejected then, and a move's change depends only on its two routes and, through the
  // makespan, on the longest other route. Under the makespan objective the skip also waits for the three
  // longest routes to stand still (SearchSolution::longest_version), so it is exact; under distance and
  // latency the makespan is only the tie-break, and a move that would improve the tie-break alone after a
  // change elsewhere is given up.
  const bool watch_longest = ce.objective() == Objective::makespan;
  // SWAP*'s route order is drawn only when it runs, so that without it the search draws what it drew before.
  const bool swap_star = options.swap_star && !s.data().mission();
  std::vector<std::size_t> route_order;
  if (swap_star) {
    route_order.resize(s.num_routes());
    std::iota(route_order.begin(), route_order.end(), std::size_t{0});
    rng.shuffle(route_order);
  }
  std::vector<std::int64_t> searched_at(n + 1, -1);  // per task: the clock when its neighbourhood was searched
  std::vector<std::uint64_t> searched_longest(n + 1, 0);
  for (bool improved = true; improved && !search.stats.stopped;) {
    improved = false;
    for (std::size_t u : order) {
      if (search.should_stop()) break;
      const std::int64_t last = searched_at[u];
      const bool skip = last >= 0 && (!watch_longest || searched_longest[u] == s.longest_version());
      searched_at[u] = search.clock();
      searched_longest[u] = s.longest_version();
      for (std::size_t v : neighbours[u]) {
        if (skip && search.unchanged_since(s.route_of(u), s.route_of(v), last)) continue;
        if (search.try_pair(u, v)) improved = true;
      }
      if (skip && search.clock() <= last) continue;  // no route changed: every transfer was rejected then
      if (search.try_transfer(u, neighbours[u])) improved = true;
    }
    if (swap_star && !search.stats.stopped && search.swap_star(route_order)) improved = true;
    if (!improved && !search.stats.stopped && search.resequence()) improved = true;
  }
  return search.stats;
}

}  // namespace rescueplan::heuristics::memetic
