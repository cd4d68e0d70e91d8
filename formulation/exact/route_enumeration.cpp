#include "formulation/exact/route_enumeration.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "formulation/exact/route_leg.h"
#include "formulation/exact/subset_row_charges.h"

namespace rescueplan::exact::detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// At most this many payload units in the completion bound's table (the payload over the unit).
constexpr double max_units = 20'000.0;

// A path of the level being extended (or the next); earlier levels keep only their steps (below), which is
// all a route's order needs, so memory goes with the labels of two levels.
struct Path {
  double reduced_cost = 0.0;
  double length_m = 0.0;
  double load_kg = 0.0;
  double time_s = 0.0;   // leaving the current task, its service done
  std::uint64_t visited = 0;  // positions in `eligible`
  CutBits rows;
  int step = -1;           // its last step in the trail
  std::uint32_t node = 0;  // position in `eligible`
  bool alive = true;
};

struct Step {
  int parent = -1;  // the step before; -1: the base
  std::uint32_t node = 0;
};

struct SetAndEnd {
  std::uint64_t visited = 0;
  std::uint32_t node = 0;
  bool operator==(const SetAndEnd& o) const { return visited == o.visited && node == o.node; }
};

struct SetAndEndHash {
  std::size_t operator()(const SetAndEnd& k) const {
    return std::hash<std::uint64_t>{}(k.visited * 0x9E3779B97F4A7C15ull + k.node);
  }
};

class Enumeration {
 public:
  Enumeration(const PricingProblem& p, const std::vector<double>& duals, const EnumerationLimits& limits)
      : p_(p), duals_(duals), limits_(limits), m_(p.eligible.size()),
        rows_(p.subset_rows, p.eligible, p.tasks->size()) {
    double least = inf;
    bool integral = true;
    for (std::size_t t : p.eligible) {
      const double d = (*p.tasks)[t].demand_kg;
      least = std::min(least, d);
      integral = integral && d == std::floor(d);
    }
    // Whole demands in whole units where the table stays small, else the least demand (every weight >= 1).
    unit_ = integral && p.payload_kg <= max_units ? 1.0 : least;
    units_ = static_cast<std::size_t>(std::floor(p.payload_kg / unit_ + 1e-6));
    for (std::size_t t : p.eligible) weight_.push_back(static_cast<std::size_t>(std::floor((*p.tasks)[t].demand_kg / unit_)));
    completion_bounds();
  }

  EnumerationResult run() {
    EnumerationResult result;
    for (std::size_t q = 0; q < m_; ++q) extend(nullptr, q);
    while (!next_.empty() && !cut_) {
      level_ = std::move(next_);
      next_.clear();
      by_key_.clear();
      for (const Path& l : level_) {
        if (!l.alive) continue;
        close(l);
        for (std::size_t q = 0; q < m_; ++q) extend(&l, q);
        if (over_limits()) break;
      }
    }
    result.labels = trail_.size();
    result.complete = !cut_;
    if (result.complete) result.routes = std::move(routes_);
    return result;
  }

 private:
  double penalty(std::size_t from, std::size_t to) const { return arc_penalty_of(p_, from, to); }
  double arc_cost(std::size_t from, std::size_t to) const {
    return (*p_.matrix)(from, to) - (to == 0 ? 0.0 : duals_[to - 1]) + penalty(from, to);
  }

  // bound_[c * m + q]: the least reduced cost of a q-route from eligible task q home, its other tasks using
  // at most c payload units, revisits allowed but no immediate return (q, s, q), subset-row charges (>= 0)
  // and range ignored: a lower bound on every elementary completion within that payload. Without 2-cycles
  // each entry keeps its best value and the best whose next task differs (Christofides, Mingozzi and Toth
  // 1981), since the best of a successor may lead straight back.
  void completion_bounds() {
    bound_.assign((units_ + 1) * m_, inf);
    std::vector<double> second((units_ + 1) * m_, inf);
    std::vector<std::size_t> next((units_ + 1) * m_, m_);  // the best's next task; m_: home
    for (std::size_t c = 0; c <= units_; ++c)
      for (std::size_t q = 0; q < m_; ++q) {
        const std::size_t at = p_.eligible[q] + 1;
        double best = arc_cost(at, 0), other = inf;
        std::size_t best_next = m_;
        for (std::size_t s = 0; s < m_; ++s) {
          if (s == q || weight_[s] > c) continue;
          const std::size_t from = (c - weight_[s]) * m_ + s;
          const double v = arc_cost(at, p_.eligible[s] + 1) + (next[from] == q ? second[from] : bound_[from]);
          if (!(v < inf)) continue;
          if (v < best) {
            other = best;
            best = v;
            best_next = s;
          } else if (v < other) {
            other = v;
          }
        }
        bound_[c * m_ + q] = best;
        second[c * m_ + q] = other;
        next[c * m_ + q] = best_next;
      }
  }

  double completion(const Path& l) const {
    const double left = std::max(0.0, p_.payload_kg - l.load_kg);
    const auto c = std::min(units_, static_cast<std::size_t>(std::floor(left / unit_ + 1e-6)));
    return bound_[c * m_ + l.node];
  }

  // A route home from path l within the threshold: kept when it is the cheapest found for its task set.
  void close(const Path& l) {
    const std::size_t at = p_.eligible[l.node] + 1;
    const double back = (*p_.matrix)(at, 0);
    if (!std::isfinite(back) || penalty(at, 0) == inf || !within(l.length_m + back, p_.range_m) ||
        !within(l.time_s + back / p_.speed_mps, p_.duration_limit_s))
      return;
    const double rc = l.reduced_cost + arc_cost(at, 0);
    if (rc > limits_.threshold) return;
    const double cost = l.length_m + back;
    auto [it, fresh] = route_of_set_.try_emplace(l.visited, routes_.size());
    if (!fresh && routes_[it->second].cost <= cost) return;
    RouteColumn column;
    for (int k = l.step; k >= 0; k = trail_[static_cast<std::size_t>(k)].parent)
      column.tasks.push_back(p_.eligible[trail_[static_cast<std::size_t>(k)].node]);
    std::reverse(column.tasks.begin(), column.tasks.end());
    column.cost = cost;
    column.reduced_cost = rc;
    if (fresh)
      routes_.push_back(std::move(column));
    else
      routes_[it->second] = std::move(column);
  }

  // From path `from` (null: the base) to eligible task q, into the next level unless dominated there.
  void extend(const Path* from, std::size_t q) {
    Path l;
    l.time_s = p_.start_s;
    std::size_t at = 0;
    if (from != nullptr) {
      l = *from;
      if (l.visited >> q & 1u) return;
      at = p_.eligible[l.node] + 1;
    }
    const std::size_t to = p_.eligible[q] + 1;
    double arrival = 0.0;
    if (!take_leg(p_, at, p_.eligible[q], l, arrival)) return;
    l.reduced_cost += arc_cost(at, to) + rows_.visit(l.rows, q);
    l.visited |= std::uint64_t{1} << q;
    l.node = static_cast<std::uint32_t>(q);
    l.alive = true;
    if (l.reduced_cost + completion(l) > limits_.threshold) return;
    std::vector<int>& here = by_key_[SetAndEnd{l.visited, l.node}];
    for (int other : here)
      if (next_[static_cast<std::size_t>(other)].alive && dominates(next_[static_cast<std::size_t>(other)], l)) return;
    std::size_t kept = 0;
    for (int other : here) {
      Path& o = next_[static_cast<std::size_t>(other)];
      if (o.alive && dominates(l, o)) o.alive = false;
      if (o.alive) here[kept++] = other;
    }
    here.resize(kept);
    l.step = static_cast<int>(trail_.size());
    trail_.push_back({from != nullptr ? from->step : -1, l.node});
    here.push_back(static_cast<int>(next_.size()));
    next_.push_back(l);
  }

  // Same set and end, so the same load: a is no longer, no later and, with the cuts a may charge once more
  // than b, no dearer in reduced cost. Every route from b is then matched by one from a at no greater cost.
  bool dominates(const Path& a, const Path& b) const {
    return a.length_m <= b.length_m && a.time_s <= b.time_s &&
           a.reduced_cost + (rows_.empty() ? 0.0 : rows_.duals(a.rows & ~b.rows)) <= b.reduced_cost;
  }

  bool over_limits() {
    if (trail_.size() > limits_.max_labels || routes_.size() > limits_.max_routes) cut_ = true;
    if (++checks_ % 256 == 0 && std::chrono::steady_clock::now() > limits_.deadline) cut_ = true;
    return cut_;
  }

  const PricingProblem& p_;
  const std::vector<double>& duals_;
  const EnumerationLimits& limits_;
  std::size_t m_ = 0;
  SubsetRowCharges rows_;
  double unit_ = 1.0;
  std::size_t units_ = 0;
  std::vector<std::size_t> weight_;  // by position in `eligible`: its demand in payload units, rounded down
  std::vector<double> bound_;
  std::vector<Step> trail_;          // every path kept, by step
  std::vector<Path> level_, next_;   // the level being extended and the next
  std::unordered_map<SetAndEnd, std::vector<int>, SetAndEndHash> by_key_;  // the next level's paths, by position
  std::vector<RouteColumn> routes_;
  std::unordered_map<std::uint64_t, std::size_t> route_of_set_;
  std::size_t checks_ = 0;
  bool cut_ = false;  // a limit ended the search
};

}  // namespace

std::string enumeration_unsupported(const PricingProblem& p) {
  if (!p.distance_cost || p.latency_cost) return "routes do not cost their length";
  if (p.sorties > 1) return "a column is a schedule of several sorties";
  if (p.eligible.size() > 64) return fmt::format("{} eligible tasks, more than 64", p.eligible.size());
  if (!std::isfinite(p.payload_kg)) return "no payload limit bounds the routes";
  double least = inf;
  for (std::size_t t : p.eligible) least = std::min(least, (*p.tasks)[t].demand_kg);
  if (!(least > 0.0)) return "a task without demand";
  if (p.payload_kg / least > max_units) return "demands too small against the payload for the completion bound";
  return {};
}

EnumerationResult enumerate_routes(const PricingProblem& problem, const std::vector<double>& duals,
                                   const EnumerationLimits& limits) {
  if (const std::string why = enumeration_unsupported(problem); !why.empty())
    throw std::invalid_argument("route enumeration: " + why);
  if (problem.eligible.empty()) return {{}, true, 0};
  return Enumeration(problem, duals, limits).run();
}

}  // namespace rescueplan::exact::detail
