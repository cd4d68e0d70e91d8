#include "formulation/exact/branch_and_price.h"

#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <stdexcept>
#include <vector>

#include "formulation/exact/capacity_cuts.h"
#include "formulation/exact/labelling_pricer.h"
#include "formulation/exact/ng_growth.h"
#include "formulation/exact/milp_cbc.h"
#include "formulation/exact/pricing_slots.h"
#include "formulation/exact/route_enumeration.h"
#include "formulation/exact/route_master.h"
#include "formulation/exact/subset_row_cuts.h"

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using Clock = std::chrono::steady_clock;
using detail::CapacityCut;
using detail::RouteColumn;
using detail::RouteMaster;
using detail::TypeSlot;

// A route the master holds: its type slot, its tasks in order (an ng-route may repeat one) and its length.
struct Column {
  std::size_t slot = 0;
  std::vector<std::size_t> tasks;
  double cost = 0.0;
  bool elementary = true;
  // Out of the master (upper bound 0) since the neighbourhoods grew: it repeats a task they now remember.
  bool relaxed_out = false;
  int lp_index = -1;
};

// A branching decision. Route counts bound the routes of one type; an arc is that of one type, by node index
// (0 the base, t + 1 task t).
struct Decision {
  enum class Kind { routes_at_most, routes_at_least, forbid_arc, require_arc } kind = Kind::forbid_arc;
  std::size_t slot = 0;
  std::size_t from = 0, to = 0;
  double routes = 0.0;
};

// A row the search added to the master, valid for every plan: a rounded capacity cut (>= its rhs) or a
// subset-row cut, held as -floor(visits / 2) x_r >= -1 so that every cut row is a >= row with a dual >= 0.
struct MasterCut {
  std::optional<CapacityCut> capacity;  // else the subset-row cut on `triple` with its memory
  std::array<std::size_t, 3> triple{};
  std::vector<bool> memory;
  double rhs = 0.0;

  double coefficient(const std::vector<std::size_t>& route) const {
    return capacity ? detail::entries_into(*capacity, route) : -detail::subset_row_coefficient(triple, memory, route);
  }
};

struct Node {
  std::vector<Decision> decisions;
  double bound = -inf;  // a valid bound on every plan the node admits (its parent's, until it is solved)
  std::size_t id = 0;
};

// The least bound first; among equal bounds, the node made first, so that a search is the same on every run.
struct LaterOrWeaker {
  bool operator()(const Node& a, const Node& b) const { return a.bound > b.bound || (a.bound == b.bound && a.id > b.id); }
};

double fractional_part_distance(double v) {  // distance to the nearest integer
  return std::abs(v - std::round(v));
}

// A route as the set-partitioning program over chosen routes sees it.
struct PartitionColumn {
  std::size_t slot = 0;
  const std::vector<std::size_t>* tasks = nullptr;  // elementary
  double cost = 0.0;
};

// The integer program over `columns` alone: each of the n tasks served once, slot k's routes between lower[k]
// and upper[k], every column binary. Plans from the restricted master and a node's enumerated routes.
OsiClpSolverInterface set_partitioning_program(std::size_t n, const std::vector<PartitionColumn>& columns,
                                               const std::vector<double>& lower, const std::vector<double>& upper) {
  OsiClpSolverInterface lp;
  lp.messageHandler()->setLogLevel(0);
  CoinPackedMatrix matrix(true, 0, 0);  // column-ordered
  matrix.setDimensions(static_cast<int>(n + lower.size()), 0);
  std::vector<double> cost, col_lo(columns.size(), 0.0), col_hi(columns.size(), 1.0);
  for (const PartitionColumn& c : columns) {
    std::vector<int> rows;
    for (std::size_t t : *c.tasks) rows.push_back(static_cast<int>(t));
    rows.push_back(static_cast<int>(n + c.slot));
    const std::vector<double> ones(rows.size(), 1.0);
    matrix.appendCol(static_cast<int>(rows.size()), rows.data(), ones.data());
    cost.push_back(c.cost);
  }
  std::vector<double> row_lo(n, 1.0), row_hi(n, 1.0);
  row_lo.insert(row_lo.end(), lower.begin(), lower.end());
  row_hi.insert(row_hi.end(), upper.begin(), upper.end());
  lp.loadProblem(matrix, col_lo.data(), col_hi.data(), cost.data(), row_lo.data(), row_hi.data());
  for (int j = 0; j < static_cast<int>(columns.size()); ++j) lp.setInteger(j);
  return lp;
}

class Search {
 public:
  Search(const Instance& instance, const TravelMatrices& travel, const BranchAndPriceOptions& options,
         const Assignment* start)
      : start_plan_(start),
        instance_(instance),
        travel_(travel),
        o_(options),
        n_(instance.num_tasks()),
        size_(n_ + 1),
        start_(Clock::now()),
        deadline_(start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit_s))),
        slots_(detail::type_slots(instance, travel, options.ng_size, true)) {
    for (const TypeSlot& slot : slots_) eligible_place_.push_back(detail::eligible_places(slot.problem.eligible, n_));
  }

  BranchAndPriceResult run();

 private:
  enum class Outcome { pruned, integral, branched, stopped, stuck };

  bool out_of_time() const { return Clock::now() >= deadline_; }
  bool prunable(double bound) const;
  bool add_column(std::size_t slot, std::vector<std::size_t> tasks, double cost);  // false: already held
  void add_cut(MasterCut cut);
  // Separation at a converged node: capacity cuts first, subset-row cuts when none is violated.
  bool separate_capacity_cuts();
  bool separate_subset_row_cuts();
  std::size_t subset_row_room() const;  // how many more subset-row cuts may join
  bool enumeration_applies() const;
  // At a converged node: the cycles of the LP's routes join the ng-neighbourhoods (BranchAndPriceOptions::
  // ng_max_size), the routes these forbid leave the master. False when nothing grew.
  bool grow_neighbourhoods();
  bool apply(const Node& node);  // false: the node admits no plan
  std::vector<std::vector<double>> pricing_penalties() const;
  Outcome solve_node(Node& node, bool root, std::vector<Node>& children);
  // The last master solution's routes per type and arc flows per type (by node index, row-major).
  struct Flows {
    std::vector<double> routes;
    std::vector<std::vector<double>> arcs;
  };
  Flows solution_flows() const;
  // The node's LP duals at convergence, as the enumeration needs them: the Lagrangian value they give and
  // each slot's least reduced cost (min(0, least) of the exact pricing).
  struct Duals {
    const std::vector<double>* tasks = nullptr;
    const std::vector<std::vector<double>>* penalties = nullptr;
    const std::vector<detail::SubsetRowDual>* rows = nullptr;
    double value = 0.0;
    std::vector<double> slot_least;
  };
  // The duals of the node's last converged LP without a subset-row cut in force, kept for the enumeration.
  struct DualsWithoutRows {
    std::vector<double> tasks;
    std::vector<std::vector<double>> penalties;
    double value = -inf;
    std::vector<double> slot_least;
  };
  // Nothing when it does not apply or a limit ended it; else the node is closed (pruned, with any better
  // plan taken) or the clock stopped CBC. With the final duals first, then, if they fail, with the node's
  // duals from before its subset-row cuts: any duals give a valid threshold, and on E-n30-k3 the final ones
  // leave more than 40 million paths where those from before the cuts leave 1.5 million.
  std::optional<Outcome> solve_by_enumeration(const Duals& d);
  std::optional<Outcome> enumerate_with(const Duals& d, double& failed_gap);
  void restricted_master_heuristic();
  // False when the evaluator refuses the plan (then it is not the node's proven optimum).
  bool offer(const std::vector<const Column*>& routes);
  Assignment assignment_of(const std::vector<const Column*>& routes) const;
  // The start plan as the first incumbent, its sorties as columns.
  void take_start(const Assignment& start);

  const Assignment* start_plan_;
  const Instance& instance_;
  const TravelMatrices& travel_;
  const BranchAndPriceOptions& o_;
  std::size_t n_, size_;
  Clock::time_point start_, deadline_;
  std::vector<TypeSlot> slots_;
  std::vector<std::vector<int>> eligible_place_;  // per slot, by task: its place in `eligible` (-1: none)
  std::unique_ptr<RouteMaster> master_;
  std::vector<Column> columns_;
  std::map<std::pair<std::size_t, std::vector<std::size_t>>, std::size_t> known_;  // (slot, tasks) -> column
  std::vector<MasterCut> cuts_;
  std::vector<std::array<std::size_t, 3>> subset_rows_;  // the triples of the subset-row cuts held
  std::vector<std::vector<double>> base_penalty_;  // the node's forbidden arcs (+infinity) per slot
  std::vector<double> lower_routes_, upper_routes_;  // the node's route-count bounds per slot
  double incumbent_ = inf;
  Assignment best_;
  bool integral_costs_ = false;
  double capacity_ = 0.0;  // the largest payload of the fleet
  std::vector<double> demand_;  // by task, for the cut separation
  // More than any plan can cost: at most 2n legs (n tasks, at most n routes), none longer than the longest
  // finite entry of a matrix. A node bound above it proves that the node holds no plan.
  double plan_cost_ceiling_ = inf;
  double failed_gap_ = inf;  // the least gap at which an enumeration gave up
  double failed_gap_without_rows_ = inf;  // likewise with the duals from before the subset-row cuts
  DualsWithoutRows without_rows_;
  BranchAndPriceResult result_;
};

bool Search::prunable(double bound) const {
  if (bound > plan_cost_ceiling_) return true;  // no plan at all in the node
  if (!std::isfinite(incumbent_)) return false;
  // Whole-number route costs: no plan costs strictly between an integer and the next, so a bound above
  // incumbent - 1 proves that none is cheaper.
  if (integral_costs_) return std::ceil(bound - 1e-6) >= incumbent_ - 1e-6;
  return bound >= incumbent_ - 1e-9 * std::max(1.0, std::abs(incumbent_));
}

bool Search::add_column(std::size_t slot, std::vector<std::size_t> tasks, double cost) {
  auto [it, fresh] = known_.try_emplace({slot, tasks}, columns_.size());
  if (!fresh) {
    // The pricer's joins of forward and backward paths may still produce a route that the forward ng rule
    // of grow_neighbourhoods forbids; whatever it prices is a route of the relaxation, so it comes back.
    Column& held = columns_[it->second];
    if (!held.relaxed_out) return false;
    held.relaxed_out = false;
    master_->set_column_upper(held.lp_index, COIN_DBL_MAX);
    return true;
  }
  Column c;
  c.slot = slot;
  c.cost = cost;
  c.elementary = detail::elementary(tasks);
  c.tasks = std::move(tasks);
  std::vector<std::pair<int, double>> cut_entries;
  for (std::size_t k = 0; k < cuts_.size(); ++k)
    if (const double e = cuts_[k].coefficient(c.tasks); e != 0.0) cut_entries.emplace_back(static_cast<int>(k), e);
  c.lp_index = master_->add(slot, {c.tasks, c.cost, 0.0}, cut_entries);
  columns_.push_back(std::move(c));
  return true;
}

void Search::add_cut(MasterCut cut) {
  std::vector<std::pair<int, double>> entries;
  for (const Column& c : columns_)
    if (const double e = cut.coefficient(c.tasks); e != 0.0) entries.emplace_back(c.lp_index, e);
  master_->add_cut(entries, cut.rhs);
  if (!cut.capacity) {
    subset_rows_.push_back(cut.triple);
    ++result_.subset_row_cuts;
  }
  cuts_.push_back(std::move(cut));
  ++result_.cuts;
}

bool Search::separate_capacity_cuts() {
  if (o_.capacity_cuts) {
    std::vector<double> flow(size_ * size_, 0.0);
    for (const std::vector<double>& of_type : solution_flows().arcs)
      for (std::size_t a = 0; a < flow.size(); ++a) flow[a] += of_type[a];
    std::vector<CapacityCut> cuts = detail::separate_capacity_cuts(flow, demand_, capacity_, o_.cuts_per_round);
    for (CapacityCut& c : cuts) {
      const double rhs = c.rhs;
      add_cut({std::move(c), {}, {}, rhs});
    }
    if (!cuts.empty()) return true;
  }
  return false;
}

std::size_t Search::subset_row_room() const {
  // The pricer holds at most 128 of them (a bit each in its labels), and the separation enumerates n^3 triples.
  if (!o_.subset_row_cuts || n_ > 100) return 0;
  const std::size_t most = std::min(o_.max_subset_row_cuts, detail::max_subset_rows);
  return most - std::min(most, subset_rows_.size());
}

bool Search::separate_subset_row_cuts() {
  const std::size_t room = subset_row_room();
  if (room == 0) return false;
  std::vector<detail::WeightedRoute> routes;
  const double* x = master_->primal();
  for (const Column& c : columns_)
    if (x[c.lp_index] > 1e-9) routes.push_back({&c.tasks, x[c.lp_index]});
  const std::vector<detail::SubsetRowCut> found =
      detail::separate_subset_row_cuts(routes, n_, subset_rows_, std::min(room, o_.cuts_per_round));
  for (const detail::SubsetRowCut& c : found) add_cut({std::nullopt, c.tasks, c.memory, -1.0});
  return !found.empty();
}

bool Search::grow_neighbourhoods() {
  const std::size_t cap = std::min<std::size_t>(o_.ng_max_size, 32);
  if (cap <= o_.ng_size) return false;
  const double* x = master_->primal();
  std::vector<bool> grown(slots_.size(), false);
  for (const Column& c : columns_) {
    if (c.elementary || x[c.lp_index] <= 1e-6) continue;
    const std::size_t added = detail::forbid_cycles(slots_[c.slot].neighbourhoods, eligible_place_[c.slot], c.tasks, cap);
    result_.ng_growths += added;
    grown[c.slot] = grown[c.slot] || added > 0;
  }
  for (Column& c : columns_) {
    if (!grown[c.slot] || c.elementary || c.relaxed_out) continue;
    if (detail::ng_route_allowed(slots_[c.slot].neighbourhoods, eligible_place_[c.slot], c.tasks)) continue;
    c.relaxed_out = true;
    master_->set_column_upper(c.lp_index, 0.0);
  }
  return std::find(grown.begin(), grown.end(), true) != grown.end();
}

bool Search::apply(const Node& node) {
  base_penalty_.assign(slots_.size(), std::vector<double>(size_ * size_, 0.0));
  lower_routes_.assign(slots_.size(), 0.0);
  upper_routes_.clear();
  for (const TypeSlot& s : slots_) upper_routes_.push_back(s.max_routes);
  const auto forbid_task = [&](std::size_t slot, std::size_t node_index) {
    for (std::size_t x = 0; x < size_; ++x) {
      base_penalty_[slot][x * size_ + node_index] = inf;
      base_penalty_[slot][node_index * size_ + x] = inf;
    }
  };
  for (const Decision& d : node.decisions) {
    std::vector<double>& pen = base_penalty_[d.slot];
    switch (d.kind) {
      case Decision::Kind::routes_at_most: upper_routes_[d.slot] = std::min(upper_routes_[d.slot], d.routes); break;
      case Decision::Kind::routes_at_least: lower_routes_[d.slot] = std::max(lower_routes_[d.slot], d.routes); break;
      case Decision::Kind::forbid_arc: pen[d.from * size_ + d.to] = inf; break;
      case Decision::Kind::require_arc:
        // The task at either end is left only along the arc by this type, and served by no other type.
        for (std::size_t x = 0; x < size_; ++x) {
          if (d.from != 0 && x != d.to) pen[d.from * size_ + x] = inf;
          if (d.to != 0 && x != d.from) pen[x * size_ + d.to] = inf;
        }
        for (std::size_t other = 0; other < slots_.size(); ++other) {
          if (other == d.slot) continue;
          if (d.from != 0) forbid_task(other, d.from);
          if (d.to != 0) forbid_task(other, d.to);
        }
        break;
    }
  }
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    if (lower_routes_[k] > upper_routes_[k]) return false;  // the decisions contradict each other
    master_->set_route_bounds(k, lower_routes_[k], upper_routes_[k]);
  }
  for (const Column& c : columns_) {
    // The pricer's own rule: a column keeps its type's limits, so only the forbidden arcs decide.
    detail::PricingProblem p = slots_[c.slot].problem;
    p.arc_penalty = &base_penalty_[c.slot];
    master_->set_column_upper(c.lp_index,
                              !c.relaxed_out && detail::route_cost_if_feasible(p, c.tasks) >= 0.0 ? COIN_DBL_MAX : 0.0);
  }
  return true;
}

std::vector<std::vector<double>> Search::pricing_penalties() const {
  std::vector<std::vector<double>> pen = base_penalty_;
  const std::vector<double> mu = master_->cut_duals();
  for (std::size_t c = 0; c < cuts_.size(); ++c) {
    if (mu[c] <= 0.0 || !cuts_[c].capacity) continue;
    const std::vector<bool>& in = cuts_[c].capacity->in_set;
    for (std::size_t j = 0; j < n_; ++j) {
      if (!in[j]) continue;
      for (std::size_t i = 0; i <= n_; ++i)
        if (i == 0 || !in[i - 1])
          for (std::vector<double>& p : pen)
            if (p[i * size_ + j + 1] != inf) p[i * size_ + j + 1] -= mu[c];
    }
  }
  return pen;
}

Search::Flows Search::solution_flows() const {
  Flows f{std::vector<double>(slots_.size(), 0.0),
          std::vector<std::vector<double>>(slots_.size(), std::vector<double>(size_ * size_, 0.0))};
  const double* x = master_->primal();
  for (const Column& c : columns_) {
    const double v = x[c.lp_index];
    if (v <= 1e-9) continue;
    f.routes[c.slot] += v;
    std::size_t from = 0;
    for (std::size_t t : c.tasks) {
      f.arcs[c.slot][from * size_ + t + 1] += v;
      from = t + 1;
    }
    f.arcs[c.slot][from * size_] += v;
  }
  return f;
}

Search::Outcome Search::solve_node(Node& node, bool root, std::vector<Node>& children) {
  without_rows_ = {};
  if (!apply(node)) return Outcome::pruned;
  std::size_t cut_rounds = 0;
  const std::size_t max_cut_rounds =
      o_.capacity_cuts || o_.subset_row_cuts ? (root ? o_.cut_rounds_root : o_.cut_rounds_node) : 0;
  while (true) {
    if (out_of_time()) return Outcome::stopped;
    if (!master_->solve()) return master_->proven_infeasible() ? Outcome::pruned : Outcome::stuck;
    const std::vector<double> duals = master_->task_duals();
    const std::vector<double> mu = master_->cut_duals();
    const std::vector<std::vector<double>> penalties = pricing_penalties();
    std::vector<detail::SubsetRowDual> row_duals;
    for (std::size_t c = 0; c < cuts_.size(); ++c)
      if (!cuts_[c].capacity && mu[c] > 0.0) row_duals.push_back({cuts_[c].triple, cuts_[c].memory, mu[c]});
    double scale = 1.0;
    for (double y : duals) scale = std::max(scale, std::abs(y));
    detail::PricingLimits limits;
    limits.max_columns = 30;
    limits.deadline = deadline_;
    std::vector<std::vector<RouteColumn>> found(slots_.size());
    std::vector<double> slot_least(slots_.size(), 0.0);
    bool any = false;
    const auto price = [&](bool exact, double& value, double& magnitude, bool& complete) {
      limits.exact = exact;
      for (std::size_t k = 0; k < slots_.size(); ++k) {
        detail::PricingProblem p = slots_[k].problem;
        p.arc_penalty = &penalties[k];
        p.subset_rows = &row_duals;
        limits.column_below = master_->count_dual(k) - 1e-7 * scale;
        detail::PricingResult r = detail::price_routes(p, slots_[k].neighbourhoods, duals, limits);
        complete = complete && r.complete;
        slot_least[k] = r.min_reduced_cost;
        value += upper_routes_[k] * r.min_reduced_cost;
        magnitude += upper_routes_[k] * std::abs(r.min_reduced_cost);
        found[k] = std::move(r.columns);
        any = any || !found[k].empty();
      }
    };
    // Routes the master already holds can come back within CLP's tolerances; only new ones go on.
    const auto add_found = [&] {
      bool added = false;
      for (std::size_t k = 0; k < slots_.size(); ++k)
        for (RouteColumn& c : found[k])
          if (add_column(k, std::move(c.tasks), c.cost)) {  // the pricer returns a route with its length
            ++result_.columns;
            added = true;
          }
      return added;
    };
    double value = 0.0, magnitude = 1.0;
    bool complete = true;
    price(false, value, magnitude, complete);
    if (any && add_found()) continue;
    // The Lagrangian value of the node's master: the task rows and the cuts relaxed with their duals (the
    // cuts' >= 0), the route-count rows kept; valid for any duals (docs/exact.md).
    value = 0.0;
    magnitude = 1.0;
    complete = true;
    any = false;
    for (double y : duals) {
      value += y;
      magnitude += std::abs(y);
    }
    for (std::size_t c = 0; c < cuts_.size(); ++c) {
      value += mu[c] * cuts_[c].rhs;
      magnitude += mu[c] * std::abs(cuts_[c].rhs);
    }
    price(true, value, magnitude, complete);
    node.bound = std::max(node.bound, value - 1e-9 * magnitude);
    if (root) result_.root_bound = node.bound;  // so far: the root may close before its cuts are done
    if (root && cuts_.empty()) result_.root_bound_without_cuts = std::max(result_.root_bound_without_cuts, node.bound);
    if (prunable(node.bound)) return Outcome::pruned;
    if (!complete) return Outcome::stopped;  // a limit cut the exact pricing: the bound so far stands
    if (any && add_found()) continue;
    // Converged: the node's LP optimum over ng-routes with the cuts so far.
    if (o_.route_enumeration && row_duals.empty())
      without_rows_ = {duals, penalties, value - 1e-9 * magnitude, slot_least};
    if (master_->artificial_use() <= 1e-7 && grow_neighbourhoods()) continue;
    if (cut_rounds < max_cut_rounds && master_->artificial_use() <= 1e-7) {
      if (separate_capacity_cuts()) {
        ++cut_rounds;
        continue;
      }
      // The enumeration's best chance may be now, before the first subset-row cut (DualsWithoutRows).
      if (row_duals.empty() && subset_row_room() > 0 && enumeration_applies())
        if (const std::optional<Outcome> closed = enumerate_with(
                {&duals, &penalties, &row_duals, value - 1e-9 * magnitude, slot_least}, failed_gap_without_rows_))
          return *closed;
      if (separate_subset_row_cuts()) {
        ++cut_rounds;
        continue;
      }
    }
    if (const std::optional<Outcome> closed =
            solve_by_enumeration({&duals, &penalties, &row_duals, value - 1e-9 * magnitude, slot_least}))
      return *closed;
    break;
  }

  const double* x = master_->primal();
  const Flows flows = solution_flows();
  const std::vector<double>& routes = flows.routes;
  const std::vector<std::vector<double>>& flow = flows.arcs;
  const bool artificial = master_->artificial_use() > 1e-7;
  // Branch on the number of routes of a type first (it moves the bound most where the LP splits routes),
  // then on the arc of a type whose flow is nearest 1/2 (ties: the longer arc, then the first).
  std::size_t best_slot = slots_.size();
  double best_score = 1e-6;
  for (std::size_t k = 0; k < slots_.size(); ++k)
    if (const double f = fractional_part_distance(routes[k]); f > best_score) {
      best_score = f;
      best_slot = k;
    }
  if (best_slot < slots_.size()) {
    Node at_most{node.decisions, node.bound, 0}, at_least{node.decisions, node.bound, 0};
    at_most.decisions.push_back({Decision::Kind::routes_at_most, best_slot, 0, 0, std::floor(routes[best_slot])});
    at_least.decisions.push_back({Decision::Kind::routes_at_least, best_slot, 0, 0, std::ceil(routes[best_slot])});
    children.push_back(std::move(at_least));
    children.push_back(std::move(at_most));
    return Outcome::branched;
  }
  std::size_t arc_slot = 0, arc = size_ * size_;
  double arc_score = 1e-6, arc_length = 0.0;
  for (std::size_t k = 0; k < slots_.size(); ++k)
    for (std::size_t a = 0; a < size_ * size_; ++a) {
      const double f = fractional_part_distance(flow[k][a]);
      const double length = (*slots_[k].problem.matrix)(a / size_, a % size_);
      if (f > arc_score + 1e-9 || (f > arc_score - 1e-9 && f > 1e-6 && length > arc_length)) {
        arc_score = f;
        arc_slot = k;
        arc = a;
        arc_length = length;
      }
    }
  if (arc < size_ * size_) {
    Node forbid{node.decisions, node.bound, 0}, require{node.decisions, node.bound, 0};
    forbid.decisions.push_back({Decision::Kind::forbid_arc, arc_slot, arc / size_, arc % size_, 0.0});
    require.decisions.push_back({Decision::Kind::require_arc, arc_slot, arc / size_, arc % size_, 0.0});
    children.push_back(std::move(require));
    children.push_back(std::move(forbid));
    return Outcome::branched;
  }
  if (artificial) return Outcome::stuck;  // whole flows yet an uncovered task: nothing left to branch on
  // Whole arc flows per type: the columns in the solution are elementary routes (each task is entered by
  // one arc of flow 1, so every route from the base follows the same arcs), one per route.
  std::vector<const Column*> chosen;
  for (const Column& c : columns_)
    if (x[c.lp_index] > 0.5) chosen.push_back(&c);
  // A plan the evaluator refuses leaves the node open: its bound stays in the search's, so nothing is called
  // optimal that was not measured.
  return offer(chosen) ? Outcome::integral : Outcome::stuck;
}

Assignment Search::assignment_of(const std::vector<const Column*>& routes) const {
  Assignment a;
  a.routes.assign(instance_.vehicles().size(), {});
  a.sortie_sizes.assign(instance_.vehicles().size(), {});
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    const VehicleType& type = instance_.vehicle_types()[slots_[k].type];
    std::vector<std::size_t> vehicles;
    for (std::size_t v = 0; v < instance_.vehicles().size(); ++v)
      if (instance_.vehicles()[v].type == slots_[k].type) vehicles.push_back(v);
    std::vector<const Column*> mine;
    for (const Column* c : routes)
      if (c->slot == k) mine.push_back(c);
    // The longest route first, each to the vehicle that is back first and may fly another sortie: the
    // distance does not depend on it, the makespan does.
    const auto duration = [&](const Column* c) { return c->cost / type.speed_mps; };
    std::stable_sort(mine.begin(), mine.end(), [&](const Column* a1, const Column* b1) {
      return duration(a1) > duration(b1) || (duration(a1) == duration(b1) && a1->tasks < b1->tasks);
    });
    std::vector<double> busy(vehicles.size(), 0.0);
    for (const Column* c : mine) {
      std::size_t pick = vehicles.size();
      for (std::size_t v = 0; v < vehicles.size(); ++v)
        if (static_cast<int>(a.sortie_sizes[vehicles[v]].size()) < type.sorties && (pick == vehicles.size() || busy[v] < busy[pick]))
          pick = v;
      if (pick == vehicles.size()) throw std::logic_error("branch-and-price: more routes than the type's sorties");
      busy[pick] += duration(c) + type.turnaround_s;
      std::vector<std::size_t>& route = a.routes[vehicles[pick]];
      route.insert(route.end(), c->tasks.begin(), c->tasks.end());
      a.sortie_sizes[vehicles[pick]].push_back(c->tasks.size());
    }
  }
  return a;
}

void Search::take_start(const Assignment& start) {
  if (start.routes.size() != instance_.vehicles().size()) return;
  const AssignmentCost evaluated = assignment_cost(instance_, travel_, start);
  if (!evaluated.feasible) return;
  for (std::size_t v = 0; v < start.routes.size(); ++v) {
    const std::vector<std::size_t>& route = start.routes[v];
    // assignment_cost accepted the plan, so its sortie sizes (if any) sum to the route's size.
    std::vector<std::size_t> sizes(start.sorties_of(v).begin(), start.sorties_of(v).end());
    if (sizes.empty()) sizes = {route.size()};  // no sortie split recorded: one sortie
    const auto slot = std::find_if(slots_.begin(), slots_.end(),
                                   [&](const TypeSlot& s) { return s.type == instance_.vehicles()[v].type; });
    if (slot == slots_.end()) continue;
    std::size_t at = 0;
    for (std::size_t s : sizes) {
      std::vector<std::size_t> tasks(route.begin() + static_cast<std::ptrdiff_t>(at),
                                     route.begin() + static_cast<std::ptrdiff_t>(at + s));
      at += s;
      if (tasks.empty()) continue;
      if (const double c = detail::route_cost_if_feasible(slot->problem, tasks); c >= 0.0)
        add_column(static_cast<std::size_t>(slot - slots_.begin()), std::move(tasks), c);
    }
  }
  incumbent_ = evaluated.total_distance_m;
  best_ = start;
}

bool Search::offer(const std::vector<const Column*>& routes) {
  double cost = 0.0;
  for (const Column* c : routes) cost += c->cost;
  if (cost >= incumbent_) return true;
  Assignment a = assignment_of(routes);
  const AssignmentCost evaluated = assignment_cost(instance_, travel_, a);
  // The master's routes keep every limit the evaluator checks for the instances branch-and-price accepts;
  // a plan it refuses anyway is not taken (and cannot be the proven optimum).
  if (!evaluated.feasible) return false;
  incumbent_ = std::min(cost, evaluated.total_distance_m);
  best_ = std::move(a);
  return true;
}

void Search::restricted_master_heuristic() {
  if (o_.primal_heuristic_nodes <= 0 || out_of_time()) return;
  std::vector<const Column*> used;
  std::vector<PartitionColumn> elementary;
  for (const Column& c : columns_)
    if (c.elementary) {
      used.push_back(&c);
      elementary.push_back({c.slot, &c.tasks, c.cost});
    }
  const OsiClpSolverInterface lp =
      set_partitioning_program(n_, elementary, std::vector<double>(slots_.size(), 0.0), detail::route_limits(slots_));
  CbcLimits limits;
  limits.stop = Termination::deadline(deadline_);
  limits.max_nodes = o_.primal_heuristic_nodes;
  const CbcRun run = run_cbc(lp, limits, 0);
  if (!run.has_solution) return;
  std::vector<const Column*> chosen;
  for (std::size_t j = 0; j < used.size(); ++j)
    if (run.solution[j] > 0.5) chosen.push_back(used[j]);
  offer(chosen);
}

bool Search::enumeration_applies() const {
  if (!o_.route_enumeration || !std::isfinite(incumbent_) || out_of_time()) return false;
  for (const TypeSlot& s : slots_)
    if (!detail::enumeration_unsupported(s.problem).empty()) return false;
  return true;
}

std::optional<Search::Outcome> Search::solve_by_enumeration(const Duals& d) {
  if (!enumeration_applies()) return std::nullopt;
  if (std::optional<Outcome> closed = enumerate_with(d, failed_gap_)) return closed;
  if (d.rows->empty() || !std::isfinite(without_rows_.value) || out_of_time()) return std::nullopt;
  const std::vector<detail::SubsetRowDual> none;
  return enumerate_with({&without_rows_.tasks, &without_rows_.penalties, &none, without_rows_.value, without_rows_.slot_least},
                        failed_gap_without_rows_);
}

std::optional<Search::Outcome> Search::enumerate_with(const Duals& d, double& failed_gap) {
  // A cheaper plan costs at most `target`. Its cost is at least the Lagrangian value plus, for each of its
  // routes, that route's reduced cost less its slot's least (the value counts every slot's routes at their
  // least): so none of its routes has a reduced cost above target - value + least.
  const double target = integral_costs_ ? incumbent_ - 1.0 : incumbent_;
  const double gap = target - d.value;
  if (gap < 0.0 || gap >= 0.8 * failed_gap) return std::nullopt;
  ++result_.enumerations;
  const double slack = 1e-7 * std::max(1.0, std::abs(incumbent_));
  std::vector<std::vector<RouteColumn>> routes(slots_.size());
  std::size_t total = 0;
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    detail::PricingProblem p = slots_[k].problem;
    p.arc_penalty = &(*d.penalties)[k];
    p.subset_rows = d.rows;
    detail::EnumerationLimits limits;
    limits.threshold = gap + d.slot_least[k] + slack;
    limits.max_routes = o_.max_enumerated_routes - std::min(o_.max_enumerated_routes, total);
    limits.max_labels = o_.max_enumeration_labels;
    limits.deadline = deadline_;
    detail::EnumerationResult r = detail::enumerate_routes(p, *d.tasks, limits);
    if (!r.complete) {
      // The clock is no sign that a smaller gap is needed.
      if (!out_of_time()) failed_gap = std::min(failed_gap, gap);
      return std::nullopt;
    }
    total += r.routes.size();
    routes[k] = std::move(r.routes);
  }
  result_.enumerated_routes = std::max(result_.enumerated_routes, total);

  // The node's plans over these routes: each task once, each slot within the node's route counts. Only
  // plans of at most `target` are sought (CBC's cutoff, one above it with whole-number costs, so that the
  // proof holds whether CBC takes the cutoff as reachable or as to be beaten by its increment): finishing
  // without one proves there is none. The master's cuts are left out: with them CBC's root is higher but
  // its nodes dearer, and E-n30-k3 took longer (docs/BENCHMARKS.md).
  std::vector<PartitionColumn> listed;
  for (std::size_t k = 0; k < slots_.size(); ++k)
    for (const RouteColumn& r : routes[k]) listed.push_back({k, &r.tasks, r.cost});
  const OsiClpSolverInterface lp = set_partitioning_program(n_, listed, lower_routes_, upper_routes_);
  CbcLimits limits;
  limits.stop = Termination::deadline(deadline_);
  limits.cutoff = integral_costs_ ? target + 1.0 : target + 1e-4 * std::max(1.0, std::abs(target));
  const CbcRun run = run_cbc(lp, limits, 0);
  // Stopped by the clock, the node's bound stands; stopped otherwise, the node is branched as before.
  if (!run.proven_optimal && !run.proven_infeasible) return out_of_time() ? std::optional(Outcome::stopped) : std::nullopt;
  ++result_.enumerated_nodes;
  if (run.has_solution && run.proven_optimal) {
    // The plan's routes join the master as columns, so that the incumbent is made of columns like any other.
    std::vector<std::pair<std::size_t, std::vector<std::size_t>>> keys;
    for (std::size_t j = 0; j < listed.size(); ++j)
      if (run.solution[j] > 0.5) {
        add_column(listed[j].slot, *listed[j].tasks, listed[j].cost);
        keys.emplace_back(listed[j].slot, *listed[j].tasks);
      }
    std::vector<const Column*> chosen;
    for (const auto& key : keys) chosen.push_back(&columns_[known_.at(key)]);
    // A plan the evaluator refuses leaves the node open, as at an integral node.
    if (!offer(chosen)) return Outcome::stuck;
  }
  return Outcome::pruned;
}

BranchAndPriceResult Search::run() {
  SolveResult& solve = result_.solve;
  set_method(solve.method, "allocation", std::string("bnp"));
  set_method(solve.method, "bnp.time_limit_s", o_.time_limit_s);
  set_method(solve.method, "bnp.ng_size", static_cast<std::int64_t>(o_.ng_size));
  set_method(solve.method, "bnp.ng_max_size", static_cast<std::int64_t>(o_.ng_max_size));
  set_method(solve.method, "bnp.capacity_cuts", o_.capacity_cuts);
  set_method(solve.method, "bnp.subset_row_cuts", o_.subset_row_cuts);
  solve.assignment.routes.assign(instance_.vehicles().size(), {});
  if (n_ == 0) {
    solve.status = PlanStatus::optimal;
    solve.cost = assignment_cost(instance_, travel_, solve.assignment);
    result_.bound = result_.root_bound = 0.0;
    return result_;
  }
  if (!detail::every_task_servable(slots_, n_)) {
    solve.status = PlanStatus::infeasible;
    solve.reason = "a task no vehicle type can serve on a route of its own";
    solve.cost = assignment_cost(instance_, travel_, solve.assignment);
    result_.bound = inf;
    return result_;
  }
  integral_costs_ = true;
  for (const TypeSlot& s : slots_) {
    capacity_ = std::max(capacity_, s.problem.payload_kg);  // +infinity (no payload limit) stays, and no cut is valid
    const DistanceMatrix& m = *s.problem.matrix;
    for (std::size_t i = 0; i < size_; ++i)
      for (std::size_t j = 0; j < size_; ++j)
        if (std::isfinite(m(i, j)) && m(i, j) != std::floor(m(i, j))) integral_costs_ = false;
  }
  result_.integral_costs = integral_costs_;
  for (const Task& t : instance_.tasks()) demand_.push_back(t.demand_kg);
  double longest = 0.0;
  for (const TypeSlot& s : slots_)
    for (std::size_t i = 0; i < size_; ++i)
      for (std::size_t j = 0; j < size_; ++j)
        if (std::isfinite((*s.problem.matrix)(i, j))) longest = std::max(longest, (*s.problem.matrix)(i, j));
  plan_cost_ceiling_ = 2.0 * static_cast<double>(n_) * longest;
  // Artificial columns at twice the ceiling: a node whose LP optimum leans on them by a half or more is
  // proven empty, which is how the search proves an instance infeasible.
  master_ = std::make_unique<RouteMaster>(
      n_, detail::route_limits(slots_), std::max(detail::artificial_route_cost(slots_, n_), 2.0 * plan_cost_ceiling_ + 1.0));
  for (std::size_t k = 0; k < slots_.size(); ++k)
    for (std::size_t t : slots_[k].problem.eligible)
      if (const double c = detail::route_cost_if_feasible(slots_[k].problem, {t}); c >= 0.0) add_column(k, {t}, c);
  if (start_plan_ != nullptr) take_start(*start_plan_);

  std::priority_queue<Node, std::vector<Node>, LaterOrWeaker> open;
  std::vector<double> unresolved;  // bounds of nodes that a limit cut or that could not be branched
  std::size_t next_id = 0;
  open.push(Node{{}, -inf, next_id++});
  bool stopped = false;
  while (!open.empty()) {
    if (out_of_time() || (o_.max_nodes > 0 && result_.nodes >= o_.max_nodes)) {
      stopped = true;
      break;
    }
    Node node = open.top();
    open.pop();
    if (prunable(node.bound)) continue;
    const bool root = result_.nodes == 0;
    std::vector<Node> children;
    const Outcome outcome = solve_node(node, root, children);
    ++result_.nodes;
    if (root || result_.nodes % 100 == 0) restricted_master_heuristic();
    if (outcome == Outcome::stopped) {
      unresolved.push_back(node.bound);
      stopped = true;
      break;
    }
    if (outcome == Outcome::stuck) unresolved.push_back(node.bound);
    for (Node& child : children) {
      child.id = next_id++;
      if (!prunable(child.bound)) open.push(std::move(child));
    }
  }
  result_.open_nodes = open.size();
  double bound = incumbent_;
  for (double b : unresolved) bound = std::min(bound, b);
  for (; !open.empty(); open.pop()) bound = std::min(bound, open.top().bound);
  if (integral_costs_ && std::isfinite(bound)) bound = std::ceil(bound - 1e-6);
  result_.bound = std::min(bound, incumbent_);
  if (std::isfinite(incumbent_)) {
    solve.assignment = best_;
    solve.cost = assignment_cost(instance_, travel_, best_);
  } else {
    solve.cost = assignment_cost(instance_, travel_, solve.assignment);
  }
  if (!stopped && unresolved.empty() && std::isfinite(incumbent_)) {
    solve.status = PlanStatus::optimal;
    result_.bound = incumbent_;
  } else if (!stopped && unresolved.empty()) {
    solve.status = PlanStatus::infeasible;
    solve.reason = "no plan exists: every node's bound exceeds what any plan can cost";
    result_.bound = inf;
  } else {
    solve.status = PlanStatus::timeout;
    solve.reason = fmt::format("{}; lower bound {:.4f}{}",
                               stopped ? "the limit ended the search" : "nodes left that could not be branched",
                               result_.bound, std::isfinite(incumbent_) ? "" : ", no plan found");
  }
  set_method(solve.method, "bnp.nodes", static_cast<std::int64_t>(result_.nodes));
  set_method(solve.method, "bnp.ng_growths", static_cast<std::int64_t>(result_.ng_growths));
  set_method(solve.method, "bnp.route_enumeration", o_.route_enumeration);
  set_method(solve.method, "bnp.enumerated_nodes", static_cast<std::int64_t>(result_.enumerated_nodes));
  if (std::isfinite(result_.bound)) set_method(solve.method, "bnp.bound", result_.bound);
  solve.runtime_s = std::chrono::duration<double>(Clock::now() - start_).count();
  return result_;
}

}  // namespace

BranchAndPriceResult solve_branch_and_price(const Instance& instance, const TravelMatrices& travel,
                                            const BranchAndPriceOptions& options, const Assignment* start) {
  if (const std::string why = options.invalid_reason(); !why.empty())
    throw std::invalid_argument("branch-and-price: " + why);
  if (const std::string why = branch_and_price_unsupported(instance, Objective::distance); !why.empty())
    throw std::invalid_argument("branch-and-price: " + why);
  return Search(instance, travel, options, start).run();
}

}  // namespace rescueplan::exact
