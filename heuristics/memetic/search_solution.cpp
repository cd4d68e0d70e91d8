#include "heuristics/memetic/search_solution.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rescueplan::heuristics::memetic {
namespace {

// A route's arrays by position, exchanged whole: a trial moves them aside and back this way, so that each
// array a route keeps is named once.
void swap_positions(SearchRoute& a, SearchRoute& b) {
  std::swap(a.nodes, b.nodes);
  std::swap(a.fwd, b.fwd);
  std::swap(a.bwd, b.bwd);
  std::swap(a.edge, b.edge);
  std::swap(a.load, b.load);
  std::swap(a.service, b.service);
}

}  // namespace

SearchSolution::SearchSolution(const SearchData& data, const std::vector<std::vector<std::size_t>>& routes)
    : data_(&data), routes_(data.num_vehicles()), route_of_(data.num_tasks() + 1, no_route),
      position_of_(data.num_tasks() + 1, 0), parts_(data.num_vehicles()) {
  for (std::size_t v = 0; v < routes_.size(); ++v) {
    SearchRoute& r = routes_[v];
    r.vehicle = v;
    r.profile = &data.vehicle(v);
    r.nodes = {0, 0};
    r.fwd = r.bwd = r.load = r.service = {0.0, 0.0};
    r.edge = {(*r.profile->matrix)(0, 0)};
    parts_[v] = part_of(v);
  }
  refresh_totals();
  for (std::size_t v = 0; v < routes_.size(); ++v) {
    static const std::vector<std::size_t> none;
    const auto& tasks = v < routes.size() ? routes[v] : none;
    set_route(v, tasks);
  }
}

void SearchSolution::set_route(std::size_t ri, std::span<const std::size_t> tasks) {
  SearchRoute& r = routes_[ri];
  for (Trial& t : trial_)
    if (t.route == ri && !t.moved) {
      // Kept for undo_trial; `tasks` may be a view of the nodes, which stay where they are, untouched.
      swap_positions(r, t.before);
      t.before.mission = r.mission;
      t.moved = true;
    }
  // Built aside (tasks may be a view of r.nodes) in a buffer kept from the last call, then swapped in.
  std::vector<std::size_t>& nodes = nodes_scratch_;
  nodes.clear();
  nodes.push_back(0);
  nodes.insert(nodes.end(), tasks.begin(), tasks.end());
  nodes.push_back(0);
  std::swap(r.nodes, nodes);
  const std::size_t k = r.nodes.size();
  SearchData::MissionLookup lookup;
  if (data_->mission()) lookup = data_->prefetch_mission_score(r.profile->type, std::span(r.nodes).subspan(1, k - 2));
  const DistanceMatrix& m = r.matrix();
  r.fwd.assign(k, 0.0);
  r.bwd.assign(k, 0.0);
  r.edge.resize(k - 1);
  r.load.assign(k, 0.0);
  r.service.assign(k, 0.0);
  for (std::size_t i = 1; i < k; ++i) {
    r.edge[i - 1] = m(r.nodes[i - 1], r.nodes[i]);
    r.fwd[i] = r.fwd[i - 1] + r.edge[i - 1];
    r.bwd[i] = r.bwd[i - 1] + m(r.nodes[i], r.nodes[i - 1]);
    r.load[i] = r.load[i - 1] + data_->demand(r.nodes[i]);
    r.service[i] = r.service[i - 1] + data_->service(r.nodes[i]);
  }
  for (std::size_t i = 1; i + 1 < k; ++i) {
    route_of_[r.nodes[i]] = ri;
    position_of_[r.nodes[i]] = i;
  }
  if (data_->mission()) {
    r.mission = data_->mission_score(r.profile->type, std::span(r.nodes).subspan(1, k - 2), lookup);
  }
  update_totals(ri);
}

void SearchSolution::begin_trial(std::size_t r1, std::size_t r2) {
  trial_[0].route = r1;
  trial_[1].route = r2 != r1 ? r2 : no_route;
  trial_[0].moved = trial_[1].moved = false;
}

void SearchSolution::undo_trial() {
  // As a copy of each route taken at begin_trial and put back, in order: its nodes' places, then the totals.
  for (Trial& t : trial_) {
    if (t.route == no_route) continue;
    SearchRoute& r = routes_[t.route];
    if (t.moved) {
      swap_positions(r, t.before);
      r.mission = t.before.mission;
    }
    for (std::size_t i = 1; i + 1 < r.nodes.size(); ++i) {
      route_of_[r.nodes[i]] = t.route;
      position_of_[r.nodes[i]] = i;
    }
    update_totals(t.route);
  }
  end_trial();
}

std::vector<std::size_t> SearchSolution::tasks_of(std::size_t r) const {
  const auto& nodes = routes_[r].nodes;
  return {nodes.begin() + 1, nodes.end() - 1};
}

void SearchSolution::tasks_of(std::size_t r, std::vector<std::size_t>& out) const {
  const auto& nodes = routes_[r].nodes;
  out.assign(nodes.begin() + 1, nodes.end() - 1);
}

SearchSolution::Part SearchSolution::part_of(std::size_t r) const {
  const SearchRoute& route = routes_[r];
  if (data_->mission()) {
    const MissionRouteScore& ms = route.mission;
    return {ms.distance_m, ms.load_excess_kg, ms.time_excess_m, ms.weighted_latency_s, ms.duration_s};
  }
  const RouteStats s = route.stats();
  return {s.length_m, CostEvaluator::load_excess(s, *route.profile), CostEvaluator::range_excess(s, *route.profile), 0.0,
          CostEvaluator::duration(s, *route.profile)};
}

void SearchSolution::refresh_totals() {
  // The longest routes before, field by field (a copy of the array became `rep movs`, slow to start for
  // 48 bytes, and this runs on most mission moves).
  std::array<std::size_t, 3> route_before;
  std::array<double, 3> duration_before;
  for (std::size_t k = 0; k < top_.size(); ++k) {
    route_before[k] = top_[k].route;
    duration_before[k] = top_[k].duration;
  }
  total_distance_ = load_excess_ = range_excess_ = latency_ = 0.0;
  over_load_ = over_range_ = 0;
  top_ = {};
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    const Part& p = parts_[i];  // current: every change of a route is followed by update_totals of it
    over_load_ += p.load_excess > 0.0;
    over_range_ += p.range_excess > 0.0;
    total_distance_ += p.distance;
    load_excess_ += p.load_excess;
    range_excess_ += p.range_excess;
    latency_ += p.latency;
    Top t{p.duration, i};
    for (auto& slot : top_)
      if (slot.route == no_route || t.duration > slot.duration) std::swap(slot, t);
  }
  updates_ = 0;
  for (std::size_t k = 0; k < top_.size(); ++k)
    if (top_[k].route != route_before[k] || top_[k].duration != duration_before[k]) {
      ++longest_version_;
      break;
    }
}

void SearchSolution::update_totals(std::size_t r) {
  const Part old = parts_[r], now = part_of(r);
  const auto finite = [](const Part& p) {
    return std::isfinite(p.distance) && std::isfinite(p.load_excess) && std::isfinite(p.range_excess) &&
           std::isfinite(p.latency) && std::isfinite(p.duration);
  };
  constexpr std::size_t refresh_every = 4096;
  if (!finite(old) || !finite(now) || !std::isfinite(total_distance_ + load_excess_ + range_excess_ + latency_) ||
      ++updates_ >= refresh_every) {
    parts_[r] = now;
    refresh_totals();
    return;
  }
  parts_[r] = now;
  total_distance_ += now.distance - old.distance;
  load_excess_ += now.load_excess - old.load_excess;
  range_excess_ += now.range_excess - old.range_excess;
  latency_ += now.latency - old.latency;
  // The running sums must not leave a rounding residue once every route is within its limits: feasible()
  // asks for exactly zero, so the routes over a limit are counted.
  over_load_ += static_cast<int>(now.load_excess > 0.0) - static_cast<int>(old.load_excess > 0.0);
  over_range_ += static_cast<int>(now.range_excess > 0.0) - static_cast<int>(old.range_excess > 0.0);
  if (over_load_ == 0) load_excess_ = 0.0;
  if (over_range_ == 0) range_excess_ = 0.0;
  // Whether the three longest change (which routes, how long), tracked as they change instead of comparing
  // a copy (see refresh_totals): a changed duration, a new route among them, or any reordering, which moves
  // route r, distinct from the others.
  bool changed = false;
  std::size_t slot = top_.size();
  for (std::size_t k = 0; k < top_.size(); ++k)
    if (top_[k].route == r) slot = k;
  if (slot < top_.size() && now.duration < top_[slot].duration) {
    refresh_totals();  // one of the longest got shorter: who replaces it needs a scan
    return;
  }
  if (slot < top_.size()) {
    changed = top_[slot].duration != now.duration;
    top_[slot].duration = now.duration;
  } else if (top_.back().route == no_route || now.duration > top_.back().duration) {
    top_.back() = {now.duration, r};
    slot = top_.size() - 1;
    changed = true;
  } else {
    return;
  }
  for (std::size_t k = slot; k > 0 && top_[k].duration > top_[k - 1].duration; --k) {
    std::swap(top_[k], top_[k - 1]);
    changed = true;
  }
  if (changed) ++longest_version_;
}

double SearchSolution::max_duration_except(std::size_t r1, std::size_t r2) const {
  for (const Top& t : top_)
    if (t.route != no_route && t.route != r1 && t.route != r2) return t.duration;
  return 0.0;
}

double SearchSolution::delta(const CostEvaluator& ce, std::size_t r1, const RouteStats& s1, std::size_t r2,
                             const RouteStats& s2) const {
  return PairDelta(*this, ce, r1, r2).exact(s1, s2);
}

// The routes' current length and excesses are their parts (the same functions of the same stats in the
// paper model, where delta is used), read rather than computed again.
SearchSolution::PairDelta::PairDelta(const SearchSolution& s, const CostEvaluator& ce, std::size_t r1, std::size_t r2)
    : ce_(&ce), p1_(s.routes_[r1].profile), p2_(r2 != no_route ? s.routes_[r2].profile : nullptr),
      o1_distance_(s.parts_[r1].distance), o1_load_(s.parts_[r1].load_excess), o1_range_(s.parts_[r1].range_excess),
      others_(s.max_duration_except(r1, r2)), makespan_(s.makespan()), tie_(ce.tie_weight() * s.makespan()),
      paid_(ce.penalty(s.parts_[r1].load_excess, s.parts_[r1].range_excess)),
      distance_objective_(ce.objective() == Objective::distance) {
  if (p2_) {
    const Part& o2 = s.parts_[r2];
    o2_distance_ = o2.distance;
    o2_load_ = o2.load_excess;
    o2_range_ = o2.range_excess;
    paid_ += ce.penalty(o2.load_excess, o2.range_excess);
  }
}

double SearchSolution::PairDelta::exact(const RouteStats& s1, const RouteStats& s2) const {
  if (!std::isfinite(s1.length_m) || !std::isfinite(s2.length_m)) return std::numeric_limits<double>::infinity();
  double new_makespan = std::max(others_, CostEvaluator::duration(s1, *p1_));
  double distance_change = s1.length_m - o1_distance_;
  double load_change = CostEvaluator::load_excess(s1, *p1_) - o1_load_;
  double range_change = CostEvaluator::range_excess(s1, *p1_) - o1_range_;
  if (p2_) {
    new_makespan = std::max(new_makespan, CostEvaluator::duration(s2, *p2_));
    distance_change += s2.length_m - o2_distance_;
    load_change += CostEvaluator::load_excess(s2, *p2_) - o2_load_;
    range_change += CostEvaluator::range_excess(s2, *p2_) - o2_range_;
  }
  const double penalty_change = ce_->load_weight() * load_change + ce_->range_weight() * range_change;
  return ce_->cost_change(new_makespan - makespan_, distance_change, penalty_change);
}

Routes SearchSolution::to_routes() const {
  Routes out(routes_.size());
  for (std::size_t v = 0; v < routes_.size(); ++v)
    for (std::size_t i = 1; i + 1 < routes_[v].nodes.size(); ++i) out[v].push_back(routes_[v].nodes[i] - 1);
  return out;
}

std::vector<std::size_t> SearchSolution::giant_tour() const {
  // Routes by the polar angle of their tasks' barycentre around the base, as HGS-CVRP writes its giant tours:
  // a stretch of the tour is then a sector of the map, so that the order crossover hands a child whole
  // neighbourhoods of each parent, not stretches of routes that lie anywhere (vehicle order). Ties (every
  // barycentre on the base, a scenario of distances without coordinates) keep vehicle order.
  const Instance& instance = data_->instance();
  const geometry::Point base = instance.base();
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t v = 0; v < routes_.size(); ++v) {
    const SearchRoute& r = routes_[v];
    if (r.empty()) continue;
    double x = 0.0, y = 0.0;
    for (std::size_t k = 1; k + 1 < r.nodes.size(); ++k) {
      const geometry::Point p = instance.location(r.nodes[k]);
      x += p.x - base.x;
      y += p.y - base.y;
    }
    order.emplace_back(x == 0.0 && y == 0.0 ? 0.0 : std::atan2(y, x), v);
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::size_t> tour;
  tour.reserve(data_->num_tasks());
  for (const auto& [angle, v] : order) tour.insert(tour.end(), routes_[v].nodes.begin() + 1, routes_[v].nodes.end() - 1);
  return tour;
}

}  // namespace rescueplan::heuristics::memetic
