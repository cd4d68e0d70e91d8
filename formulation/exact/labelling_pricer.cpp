#include "formulation/exact/labelling_pricer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>
#include <tuple>

#include "formulation/exact/route_leg.h"
#include "formulation/exact/subset_row_charges.h"

namespace rescueplan::exact::detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();


struct Label {
  double reduced_cost = 0.0;
  double load_kg = 0.0;
  double length_m = 0.0;
  double time_s = 0.0;  // leaving the current task, its service done
  int parent = -1;      // index in the pool; -1: the first task after the base
  std::uint32_t node = 0;    // position in problem.eligible
  std::uint32_t visits = 0;
  std::uint32_t memory = 0;  // bit b: neighbourhood[node][b] may not be visited next (ng-memory)
  CutBits rows;              // bit c: an odd number of visits to subset-row cut c's tasks, not yet forgotten
  std::uint32_t sortie = 0;  // sorties finished before the current one (multi-sortie schedules)
  bool alive = true;
  bool backward = false;    // a path from its task back to the base, extended towards the base's first leg
  bool new_sortie = false;  // its task is the first of a sortie after a turnaround at the base
};


// What a dominance scan or a join reads of a label first, held beside its id in the lists per task so
// that scanning a list stays within a few cache lines; the pool is read only for the candidates that pass.
struct LabelKey {
  double reduced_cost = 0.0;
  double load_kg = 0.0;
  std::uint32_t memory = 0;
  std::uint32_t more = 0;  // Labelling::more_visits
  int id = -1;
};

class Labelling {
 public:
  Labelling(const PricingProblem& p, const std::vector<std::vector<std::size_t>>& neighbourhoods,
            const std::vector<double>& duals, const PricingLimits& limits)
      : p_(p), duals_(duals), limits_(limits), m_(p.eligible.size()) {
    // Neighbourhoods by position in `eligible`, and each position's place in every neighbourhood.
    std::vector<int> position(p.tasks->size(), -1);
    for (std::size_t i = 0; i < m_; ++i) position[p.eligible[i]] = static_cast<int>(i);
    neighbours_.resize(m_);
    place_.assign(m_, std::vector<int>(m_, -1));
    for (std::size_t i = 0; i < m_; ++i) {
      for (std::size_t t : neighbourhoods[i]) neighbours_[i].push_back(static_cast<std::size_t>(position[t]));
      for (std::size_t b = 0; b < neighbours_[i].size(); ++b) place_[i][neighbours_[i][b]] = static_cast<int>(b);
    }
    double least_demand = inf;
    for (std::size_t t : p.eligible) least_demand = std::min(least_demand, (*p.tasks)[t].demand_kg);
    least_demand_ = least_demand;
    // An elementary route visits each eligible task at most once, and no more tasks than the payload holds
    // of the lightest: the cap keeps every elementary route and ends ng-cycles of weightless tasks.
    max_visits_ = m_;
    sorties_ = std::max<std::size_t>(p.sorties, 1);
    per_sortie_ = m_;
    if (least_demand > 0.0 && std::isfinite(p.payload_kg))
      per_sortie_ = std::min<std::size_t>(m_, static_cast<std::size_t>(std::floor(p.payload_kg / least_demand + 1e-9)));
    max_visits_ = std::min(m_, per_sortie_ * sorties_);
    completion_bounds();
    // Bidirectional labelling, split at half the payload, where load is a resource every task consumes and
    // time binds nothing (no deadline, no duration limit): forward labels are extended while they carry at
    // most half the payload, backward ones (paths back to the base) likewise, and the two are joined across
    // every arc. Each route is found: its forward part up to the first task that takes the load past half,
    // its backward part the rest (under half). The ng-memories of a joined pair must be disjoint, which is
    // exactly when the whole is an ng-route. Memories as sets of tasks need at most 64 eligible tasks.
    bool timed = std::isfinite(p.duration_limit_s);
    for (std::size_t t : p.eligible) timed = timed || std::isfinite((*p.tasks)[t].deadline_s);
    // A resource that limits nothing is no reason to keep a label: without a range the length only counts
    // in the reduced cost, and without deadlines, a duration limit or a latency cost nor does the time. On
    // CVRPLIB instances (no range) comparing lengths kept most labels alive.
    length_binds_ = std::isfinite(p.range_m);
    time_binds_ = timed || p.latency_cost;
    both_ = !timed && least_demand > 0.0 && std::isfinite(p.payload_kg) && m_ >= 2 && m_ <= 64 && p.distance_cost;
    half_ = p.payload_kg / 2.0;
    rows_ = SubsetRowCharges(p.subset_rows, p.eligible, p.tasks->size());
  }

  PricingResult run() {
    PricingResult result;
    std::vector<int> level;
    node_labels_.assign(m_, {});
    for (std::size_t q = 0; q < m_ && max_visits_ > 0; ++q) extend(-1, q, level);
    std::vector<std::pair<double, int>> closures;
    std::vector<std::tuple<double, int, int>> joins;  // reduced cost, forward label, backward label
    double least = 0.0;
    bool cut = false;
    for (std::size_t visits = 1; !level.empty() && !cut; ++visits) {
      if (!limits_.exact) trim(level);
      std::vector<int> next;
      for (std::size_t index = 0; index < level.size(); ++index) {
        const int id = level[index];
        if (!pool_[id].alive) continue;
        const Label& l = pool_[id];
        const std::size_t at = p_.eligible[l.node] + 1;
        const double back = (*p_.matrix)(at, 0);
        if (within(l.length_m + back, p_.range_m) && within(l.time_s + back / p_.speed_mps, p_.duration_limit_s) &&
            penalty(at, 0) < inf) {
          const double rc = l.reduced_cost + arc_cost(at, 0);
          least = std::min(least, rc);
          if (rc < limits_.column_below) closures.emplace_back(rc, id);
        }
        if (visits < max_visits_ && (!both_ || l.load_kg <= half_))
          for (std::size_t q = 0; q < m_; ++q) extend(id, q, next);
        if (visits < max_visits_ && pool_[id].sortie + 1 < sorties_)
          for (std::size_t q = 0; q < m_; ++q) extend(id, q, next, true);
        if (out_of_budget()) {
          cut = true;
          // Every route not yet closed extends a label not yet extended (the rest of this level, or the
          // next; a dominated label's routes are matched by its dominator's): their reduced cost plus the
          // completion bound bounds what the unfinished search could still find.
          if (limits_.exact && !both_) {
            for (std::size_t rest = index + 1; rest < level.size(); ++rest) least = std::min(least, optimistic(level[rest]));
            for (int open : next) least = std::min(least, optimistic(open));
          }
          break;
        }
      }
      level = std::move(next);
    }
    if (both_ && !cut) cut = !backward_and_join(least, joins);
    // Cut in the bidirectional search: every route extends some live forward label (its first task's, or
    // a dominator's), so the least of their reduced cost plus completion bound bounds what was not found.
    if (both_ && cut && limits_.exact)
      for (int id = 0; id < static_cast<int>(pool_.size()); ++id)
        if (!pool_[id].backward) least = std::min(least, optimistic(id));
    result.labels = pool_.size();
    result.complete = limits_.exact && !cut;
    result.bounded = limits_.exact;
    result.min_reduced_cost = least;
    for (const auto& [rc, id] : closures) joins.emplace_back(rc, id, -1);
    // The most negative few, with room for the same route found by several joins.
    const std::size_t keep = 8 * limits_.max_columns;
    if (joins.size() > keep) {
      std::nth_element(joins.begin(), joins.begin() + static_cast<std::ptrdiff_t>(keep), joins.end());
      joins.resize(keep);
    }
    std::sort(joins.begin(), joins.end());
    // A route found by several joins (split at different tasks) is returned once.
    std::set<std::vector<std::size_t>> seen;
    for (const auto& [rc, f, b] : joins) {
      if (result.columns.size() >= limits_.max_columns) break;
      RouteColumn column;
      std::vector<bool> opens;  // by visit: the first of a later sortie
      for (int at = f; at >= 0; at = pool_[at].parent) {
        column.tasks.push_back(p_.eligible[pool_[at].node]);
        opens.push_back(pool_[at].new_sortie);
      }
      std::reverse(column.tasks.begin(), column.tasks.end());
      std::reverse(opens.begin(), opens.end());
      for (int at = b; at >= 0; at = pool_[at].parent) {
        column.tasks.push_back(p_.eligible[pool_[at].node]);
        opens.push_back(false);
      }
      if (!seen.insert(column.tasks).second) continue;
      double length = 0.0;
      std::size_t from = 0;
      for (std::size_t t : column.tasks) {
        length += (*p_.matrix)(from, t + 1);
        from = t + 1;
      }
      column.cost = p_.distance_cost ? length + (*p_.matrix)(from, 0) : p_.latency_cost ? schedule_latency(column.tasks, opens) : 0.0;
      column.reduced_cost = rc;
      result.columns.push_back(std::move(column));
    }
    return result;
  }

 private:
  double penalty(std::size_t from, std::size_t to) const { return arc_penalty_of(p_, from, to); }
  // Timed as the labels are: from start_s, each later sortie after the way home and the turnaround.
  double schedule_latency(const std::vector<std::size_t>& tasks, const std::vector<bool>& opens) const {
    double time = p_.start_s, latency = 0.0;
    std::size_t at = 0;
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      const std::size_t t = tasks[k];
      if (opens[k]) {
        time += (*p_.matrix)(at, 0) / p_.speed_mps + p_.turnaround_s;
        at = 0;
      }
      time = std::max(time + (*p_.matrix)(at, t + 1) / p_.speed_mps, (*p_.tasks)[t].release_s);
      latency += (*p_.tasks)[t].priority * time;
      time += (*p_.tasks)[t].service_time_s;
      at = t + 1;
    }
    return latency;
  }

  // +infinity for a forbidden arc. Without the latency, which only adds (priorities are >= 0): the
  // completion bounds built on it stay lower bounds for the latency cost.
  double arc_cost(std::size_t from, std::size_t to) const {
    return (p_.distance_cost ? (*p_.matrix)(from, to) : 0.0) - (to == 0 ? 0.0 : duals_[to - 1]) + penalty(from, to);
  }

  // Every extension of b is open to a, at no greater reduced cost. The visit cap enters as the visits still
  // allowed, not the visits made: where the payload bounds them tighter than the cap, a label with more
  // visits but less load still dominates. A subset-row cut where a has made an odd number of visits and b
  // an even one can charge a's extensions once more than b's: a must be cheaper by those duals.
  bool dominates(const Label& a, const Label& b) const {
    return a.reduced_cost <= b.reduced_cost && a.load_kg <= b.load_kg && (!length_binds_ || a.length_m <= b.length_m) &&
           (!time_binds_ || a.time_s <= b.time_s) && a.sortie <= b.sortie && (a.memory & ~b.memory) == 0 &&
           more_visits(a) >= more_visits(b) &&
           (rows_.empty() || a.reduced_cost + rows_.duals(a.rows & ~b.rows) <= b.reduced_cost);
  }

  // The most tasks a label may still visit: by the visit cap, and by the payload left over the least demand
  // plus what the sorties left can carry.
  std::size_t more_visits(const Label& l) const {
    std::size_t more = max_visits_ - std::min<std::size_t>(max_visits_, l.visits);
    if (least_demand_ > 0.0 && std::isfinite(p_.payload_kg))
      more = std::min(more, static_cast<std::size_t>(std::max(0.0, std::floor((p_.payload_kg - l.load_kg) / least_demand_ + 1e-9))) +
                                (sorties_ - 1 - std::min<std::size_t>(sorties_ - 1, l.sortie)) * per_sortie_);
    return more;
  }

  // The least reduced cost of any route extending a live label (its completion bound), +infinity when dead.
  double optimistic(int id) const {
    const Label& l = pool_[id];
    return l.alive ? l.reduced_cost + completion_[more_visits(l)][l.node] : inf;
  }

  // completion_[r][q]: the least reduced cost of going on from eligible task q (its dual already counted)
  // through at most r more tasks back to the base, every resource ignored and revisits allowed: a lower bound
  // on any route's remainder.
  void completion_bounds() {
    completion_.assign(max_visits_ + 1, std::vector<double>(m_, inf));
    for (std::size_t q = 0; q < m_; ++q) completion_[0][q] = arc_cost(p_.eligible[q] + 1, 0);
    for (std::size_t r = 1; r <= max_visits_; ++r)
      for (std::size_t q = 0; q < m_; ++q) {
        double best = completion_[r - 1][q];
        for (std::size_t s = 0; s < m_; ++s)
          if (s != q) best = std::min(best, arc_cost(p_.eligible[q] + 1, p_.eligible[s] + 1) + completion_[r - 1][s]);
        completion_[r][q] = best;
      }
  }

  // From label `from` (-1: the base at the start) to eligible task q; `via_base`: back to the base first,
  // the turnaround there, and q opens the schedule's next sortie.
  void extend(int from, std::size_t q, std::vector<int>& next, bool via_base = false) {
    Label l;
    l.time_s = p_.start_s;
    const Task& task = (*p_.tasks)[p_.eligible[q]];
    const std::size_t to = p_.eligible[q] + 1;
    std::size_t at = 0;
    std::uint32_t memory = 1u;  // q itself, first in its own neighbourhood
    if (from >= 0) {
      if (!ng_step(pool_[from], q, memory)) return;
      at = p_.eligible[pool_[from].node] + 1;
      l = pool_[from];
    }
    l.memory = memory;
    l.new_sortie = via_base;
    if (via_base) {
      const double home = (*p_.matrix)(at, 0);
      if (!std::isfinite(home) || penalty(at, 0) == inf || !within(l.length_m + home, p_.range_m) ||
          !within(l.time_s + home / p_.speed_mps, p_.duration_limit_s))
        return;
      l.reduced_cost += arc_cost(at, 0);
      l.time_s += home / p_.speed_mps + p_.turnaround_s;
      l.load_kg = 0.0;
      l.length_m = 0.0;
      l.sortie += 1;
      at = 0;
    }
    double arrival = 0.0;
    if (!take_leg(p_, at, p_.eligible[q], l, arrival)) return;
    l.reduced_cost += arc_cost(at, to);
    if (p_.latency_cost) l.reduced_cost += task.priority * arrival;
    l.reduced_cost += rows_.visit(l.rows, q);
    l.visits += 1;
    l.node = static_cast<std::uint32_t>(q);
    l.parent = from;
    l.alive = true;
    // No route through it could be returned (below column_below) or lower the bound's min(0, least); the
    // threshold is above 0 when a route-count row's lower bound binds (branching on the number of routes).
    if (l.reduced_cost + completion_[more_visits(l)][q] >= std::max(0.0, limits_.column_below)) return;
    keep_undominated(node_labels_[q], l, next);
  }

  // Whether a label at `from` may go on to q (q not in its ng-memory), and the memory it would have there.
  bool ng_step(const Label& from, std::size_t q, std::uint32_t& memory) const {
    const int b = place_[from.node][q];
    if (b >= 0 && (from.memory >> b & 1u)) return false;
    memory = 1u;  // q itself, first in its own neighbourhood
    for (std::size_t bit = 0; bit < neighbours_[from.node].size(); ++bit)
      if (from.memory >> bit & 1u)
        if (const int b2 = place_[q][neighbours_[from.node][bit]]; b2 >= 0) memory |= 1u << b2;
    return true;
  }

  // Stores l among the live labels `here` of its task and in the next level, unless one of them dominates
  // it; those it dominates die.
  // One pass over `here`: dominance is transitive, so the labels l dominates before one is found that
  // dominates l are dominated by that one too, and may die either way.
  // The keys decide most pairs: a label that passes them is read whole (dominates() repeats them).
  void keep_undominated(std::vector<LabelKey>& here, const Label& l, std::vector<int>& next) {
    const auto more = static_cast<std::uint32_t>(more_visits(l));
    std::size_t kept = 0;
    for (std::size_t k = 0; k < here.size(); ++k) {
      const LabelKey& key = here[k];
      if (key.reduced_cost <= l.reduced_cost && key.load_kg <= l.load_kg && (key.memory & ~l.memory) == 0 &&
          key.more >= more) {
        const Label& other = pool_[key.id];
        if (!other.alive) continue;
        if (dominates(other, l)) {
          here.erase(here.begin() + static_cast<std::ptrdiff_t>(kept), here.begin() + static_cast<std::ptrdiff_t>(k));
          return;
        }
      }
      if (l.reduced_cost <= key.reduced_cost && l.load_kg <= key.load_kg && (l.memory & ~key.memory) == 0 &&
          more >= key.more) {
        Label& other = pool_[key.id];
        if (!other.alive) continue;
        if (dominates(l, other)) {
          other.alive = false;
          continue;
        }
      }
      here[kept++] = key;
    }
    here.resize(kept);
    here.push_back({l.reduced_cost, l.load_kg, l.memory, more, static_cast<int>(pool_.size())});
    next.push_back(static_cast<int>(pool_.size()));
    pool_.push_back(l);
  }

  bool out_of_budget() {
    return pool_.size() > limits_.max_labels || (++checks_ % 512 == 0 && std::chrono::steady_clock::now() > limits_.deadline);
  }

  // The tasks a label's ng-memory holds, as a set of positions in `eligible`.
  std::uint64_t memory_set(const Label& l) const {
    std::uint64_t set = 0;
    for (std::size_t bit = 0; bit < neighbours_[l.node].size(); ++bit)
      if (l.memory >> bit & 1u) set |= std::uint64_t{1} << neighbours_[l.node][bit];
    return set;
  }

  // A backward label at q: the path q -> ... -> base. Its reduced cost counts the arcs of the path and the
  // duals of the tasks after q (q's own comes with the arc that enters it in a join).
  void extend_backward(int from, std::size_t q, std::vector<int>& next) {
    Label l;
    const Task& task = (*p_.tasks)[p_.eligible[q]];
    const std::size_t at = p_.eligible[q] + 1;
    std::size_t to = 0;
    std::uint32_t memory = 1u;
    if (from >= 0) {
      if (!ng_step(pool_[from], q, memory)) return;
      to = p_.eligible[pool_[from].node] + 1;
      l = pool_[from];
    }
    l.memory = memory;
    const double leg = (*p_.matrix)(at, to);
    const double out = (p_.return_lengths != nullptr ? *p_.return_lengths : *p_.matrix)(0, at);
    if (!std::isfinite(leg) || !std::isfinite(out) || penalty(at, to) == inf) return;
    l.load_kg += task.demand_kg;
    l.length_m += leg;
    l.time_s = 0.0;
    if (!within(l.load_kg, p_.payload_kg) || !within(out + l.length_m, p_.range_m)) return;
    l.reduced_cost += arc_cost(at, to);
    l.reduced_cost += rows_.visit(l.rows, q);  // q's own visit: its dual comes with the joining arc, its subset rows with the label
    l.visits += 1;
    l.node = static_cast<std::uint32_t>(q);
    l.parent = from;
    l.alive = true;
    l.backward = true;
    keep_undominated(back_labels_[q], l, next);
  }

  // The backward labelling, then every join of a live forward label at i and a live backward label at q
  // across the arc i -> q. False when a limit cut it.
  bool backward_and_join(double& least, std::vector<std::tuple<double, int, int>>& joins) {
    back_labels_.assign(m_, {});
    std::vector<int> level;
    for (std::size_t q = 0; q < m_; ++q) extend_backward(-1, q, level);
    for (std::size_t visits = 1; !level.empty(); ++visits) {
      if (!limits_.exact) trim(level);
      std::vector<int> next;
      for (const int id : level) {
        if (!pool_[id].alive) continue;
        if (visits < max_visits_ && pool_[id].load_kg <= half_)
          for (std::size_t q = 0; q < m_; ++q) extend_backward(id, q, next);
        if (out_of_budget()) return false;
      }
      level = std::move(next);
    }
    const double keep_below = std::max(0.0, limits_.column_below);
    // Live backward labels only, by reduced cost, so that a join's scan stops at the first too dear to
    // matter; what the join tests, side by side.
    struct Backward {
      double reduced_cost, load_kg, length_m;
      std::uint64_t set;  // memory_set
      std::uint32_t visits;
      int id;
    };
    std::vector<std::vector<Backward>> backward(m_);
    for (std::size_t q = 0; q < m_; ++q) {
      for (const LabelKey& key : back_labels_[q]) {
        const Label& b = pool_[key.id];
        if (b.alive) backward[q].push_back({b.reduced_cost, b.load_kg, b.length_m, memory_set(b), b.visits, key.id});
      }
      std::stable_sort(backward[q].begin(), backward[q].end(),
                       [](const Backward& a, const Backward& b) { return a.reduced_cost < b.reduced_cost; });
    }
    for (std::size_t i = 0; i < m_; ++i) {
      const std::size_t at = p_.eligible[i] + 1;
      for (const LabelKey& key : node_labels_[i]) {
        const int f = key.id;
        const Label& fl = pool_[f];
        if (!fl.alive) continue;
        const std::uint64_t f_set = memory_set(fl);
        for (std::size_t q = 0; q < m_; ++q) {
          const std::size_t to = p_.eligible[q] + 1;
          if (f_set >> q & 1u) continue;
          const double leg = (*p_.matrix)(at, to);
          if (!std::isfinite(leg) || penalty(at, to) == inf) continue;
          const double arc = arc_cost(at, to);
          for (const Backward& bk : backward[q]) {
            double rc = fl.reduced_cost + arc + bk.reduced_cost;
            if (rc >= keep_below) break;
            if (!within(fl.load_kg + bk.load_kg, p_.payload_kg) || !within(fl.length_m + leg + bk.length_m, p_.range_m) ||
                fl.visits + bk.visits > max_visits_ || (f_set & bk.set) != 0)
              continue;
            const int b = bk.id;
            const Label& bl = pool_[b];
            // A subset-row cut with an odd count on both sides has one more pair in the whole route.
            if (!rows_.empty()) {
              rc += rows_.duals(fl.rows & bl.rows);
              if (rc >= keep_below) continue;
            }
            least = std::min(least, rc);
            if (rc < limits_.column_below) joins.emplace_back(rc, f, b);
          }
          if (out_of_budget()) return false;
        }
      }
    }
    return true;
  }

  // The heuristic keeps, at each task, only the labels_per_task labels of least reduced cost of a level.
  void trim(std::vector<int>& level) {
    std::vector<std::vector<int>> by_node(m_);
    for (int id : level)
      if (pool_[id].alive) by_node[pool_[id].node].push_back(id);
    level.clear();
    for (auto& ids : by_node) {
      std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return pool_[a].reduced_cost < pool_[b].reduced_cost; });
      for (std::size_t k = 0; k < ids.size(); ++k)
        if (k < limits_.labels_per_task)
          level.push_back(ids[k]);
        else
          pool_[ids[k]].alive = false;
    }
  }

  const PricingProblem& p_;
  const std::vector<double>& duals_;
  const PricingLimits& limits_;
  std::size_t m_ = 0;
  std::size_t max_visits_ = 0;
  std::size_t sorties_ = 1, per_sortie_ = 0;  // a schedule's sorties, and the visits one can hold
  double least_demand_ = 0.0;
  std::vector<std::vector<std::size_t>> neighbours_;
  std::vector<std::vector<int>> place_;
  std::vector<std::vector<double>> completion_;
  std::vector<Label> pool_;
  std::vector<std::vector<LabelKey>> node_labels_;
  std::vector<std::vector<LabelKey>> back_labels_;  // backward labels per task (the dead ones may linger)
  SubsetRowCharges rows_;
  bool both_ = false;                          // bidirectional (see the constructor)
  bool length_binds_ = true, time_binds_ = true;  // whether dominance compares them (see the constructor)
  double half_ = 0.0;
  std::size_t checks_ = 0;
};

}  // namespace

std::vector<std::vector<std::size_t>> ng_neighbourhoods(const PricingProblem& problem) {
  const DistanceMatrix& d = *problem.matrix;
  const std::size_t size = std::clamp<std::size_t>(problem.ng_size, 1, 32);
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t t : problem.eligible) {
    std::vector<std::size_t> others;
    for (std::size_t s : problem.eligible)
      if (s != t) others.push_back(s);
    // Nearest by the symmetric sum, ties by index: the same neighbourhoods on every run.
    std::stable_sort(others.begin(), others.end(), [&](std::size_t a, std::size_t b) {
      return d(t + 1, a + 1) + d(a + 1, t + 1) < d(t + 1, b + 1) + d(b + 1, t + 1);
    });
    std::vector<std::size_t> hood{t};
    for (std::size_t k = 0; k < others.size() && hood.size() < size; ++k) hood.push_back(others[k]);
    out.push_back(std::move(hood));
  }
  return out;
}

PricingResult price_routes(const PricingProblem& problem, const std::vector<std::vector<std::size_t>>& neighbourhoods,
                           const std::vector<double>& duals, const PricingLimits& limits) {
  if (problem.eligible.empty()) {
    PricingResult none;
    none.complete = none.bounded = limits.exact;
    return none;
  }
  return Labelling(problem, neighbourhoods, duals, limits).run();
}

double route_cost_if_feasible(const PricingProblem& p, const std::vector<std::size_t>& tasks) {
  double load = 0.0, length = 0.0, time = p.start_s, latency = 0.0;
  std::size_t at = 0;
  for (std::size_t t : tasks) {
    const Task& task = (*p.tasks)[t];
    length += (*p.matrix)(at, t + 1);
    time = std::max(time + (*p.matrix)(at, t + 1) / p.speed_mps, task.release_s);
    latency += task.priority * time;
    if (!within(time, task.deadline_s)) return -1.0;
    time += task.service_time_s;
    load += task.demand_kg;
    at = t + 1;
  }
  length += (*p.matrix)(at, 0);
  time += (*p.matrix)(at, 0) / p.speed_mps;
  if (p.arc_penalty != nullptr) {
    const std::size_t size = p.tasks->size() + 1;
    std::size_t from = 0;
    for (std::size_t t : tasks) {
      if ((*p.arc_penalty)[from * size + t + 1] == inf) return -1.0;
      from = t + 1;
    }
    if ((*p.arc_penalty)[from * size] == inf) return -1.0;
  }
  if (!within(load, p.payload_kg) || !within(length, p.range_m) || !within(time, p.duration_limit_s) ||
      !std::isfinite(length))
    return -1.0;
  return p.distance_cost ? length : p.latency_cost ? latency : 0.0;
}

}  // namespace rescueplan::exact::detail
