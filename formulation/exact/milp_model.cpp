#include "formulation/exact/milp_model.h"

#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rescueplan::exact {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Rows and columns gathered before one loadProblem call.
class ModelBuilder {
 public:
  int add_column(double lo, double hi, double cost, bool integer) {
    col_lo_.push_back(lo);
    col_hi_.push_back(hi);
    cost_.push_back(cost);
    integer_.push_back(integer);
    return static_cast<int>(cost_.size()) - 1;
  }
  void add_row(const std::vector<std::pair<int, double>>& terms, double lo, double hi) {
    CoinPackedVector row;
    for (const auto& [col, value] : terms) row.insert(col, value);
    rows_.push_back(row);
    row_lo_.push_back(lo);
    row_hi_.push_back(hi);
  }
  void load(OsiClpSolverInterface& solver) const {
    CoinPackedMatrix matrix(false, 0.0, 0.0);
    matrix.setDimensions(0, static_cast<int>(cost_.size()));
    for (const auto& row : rows_) matrix.appendRow(row);
    solver.loadProblem(matrix, col_lo_.data(), col_hi_.data(), cost_.data(), row_lo_.data(), row_hi_.data());
    for (std::size_t c = 0; c < integer_.size(); ++c)
      if (integer_[c]) solver.setInteger(static_cast<int>(c));
  }

 private:
  std::vector<double> col_lo_, col_hi_, cost_, row_lo_, row_hi_;
  std::vector<bool> integer_;
  std::vector<CoinPackedVector> rows_;
};

}  // namespace

bool milp_times_from_ready(const Instance& instance, Objective objective) {
  if (instance.has_release_times()) return true;
  if (objective != Objective::makespan) return false;
  const VehicleType* first = nullptr;
  for (const VehicleType& type : instance.vehicle_types()) {
    if (type.count <= 0) continue;
    if (first != nullptr && type.ready_s != first->ready_s) return true;
    if (first == nullptr) first = &type;
  }
  return false;
}

MilpModel build_milp_model(const Instance& instance, const TravelMatrices& travel, Objective objective) {
  MilpModel model;
  const bool timed = milp_times_from_ready(instance, objective);
  const std::size_t n = instance.num_tasks();
  const auto& tasks = instance.tasks();
  std::vector<std::size_t>& types = model.types;
  std::vector<MilpArc>& arcs = model.arcs;

  // The types that take part, and bounds for the big-M constants.
  for (std::size_t k = 0; k < instance.vehicle_types().size(); ++k)
    if (instance.vehicle_types()[k].count > 0) types.push_back(k);
  double length_bound = 0.0, total_demand = 0.0, total_service = 0.0, slowest = inf;
  for (std::size_t j = 0; j <= n; ++j) {
    double longest_in = 0.0;
    for (std::size_t k : types) {
      const DistanceMatrix& m = travel.of(instance.vehicle_types()[k].kind);
      for (std::size_t i = 0; i <= n; ++i)
        if (i != j && m.reachable(i, j)) longest_in = std::max(longest_in, m(i, j));
    }
    length_bound += longest_in;
  }
  for (const Task& t : tasks) {
    total_demand += t.demand_kg;
    total_service += t.service_time_s;
  }
  for (std::size_t k : types) slowest = std::min(slowest, instance.vehicle_types()[k].speed_mps);
  // Timed from the ready times with waits for releases, no time of a feasible plan exceeds the latest of
  // them plus every leg and every service: the big-M rows stay valid.
  double latest_start = 0.0;
  if (timed) {
    for (const Task& t : tasks) latest_start = std::max(latest_start, t.release_s);
    for (std::size_t k : types) latest_start = std::max(latest_start, instance.vehicle_types()[k].ready_s);
  }
  const double time_bound = length_bound / slowest + total_service + latest_start;

  ModelBuilder b;
  for (std::size_t slot = 0; slot < types.size(); ++slot) {
    const VehicleType& type = instance.vehicle_types()[types[slot]];
    const DistanceMatrix& m = travel.of(type.kind);
    const auto carries = [&](std::size_t i) { return i == 0 || tasks[i - 1].demand_kg <= type.payload_kg; };
    for (std::size_t i = 0; i <= n; ++i)
      for (std::size_t j = 0; j <= n; ++j)
        if (i != j && m.reachable(i, j) && carries(i) && carries(j))
          arcs.push_back({slot, i, j, b.add_column(0.0, 1.0, objective == Objective::distance ? m(i, j) : 0.0, true), m(i, j)});
  }
  // Valid tightenings, for any matrix: task i is reached by some arc and left by some arc, so its time is at
  // least its cheapest entry plus service, and the makespan at least its time plus its cheapest exit.
  std::vector<double> entry(n + 1, inf), exit(n + 1, inf);
  for (const MilpArc& a : arcs) {
    const VehicleType& type = instance.vehicle_types()[types[a.type_slot]];
    const double leg = a.length_m / type.speed_mps;
    if (a.to != 0) entry[a.to] = std::min(entry[a.to], leg + tasks[a.to - 1].service_time_s);
    if (a.from != 0) exit[a.from] = std::min(exit[a.from], leg);
  }
  // time[i] is the time leaving task i (its service done); with releases at least its release plus service
  // (the vehicle waits there), together with the arc rows max(previous + leg, release) + service.
  if (timed)
    for (std::size_t i = 1; i <= n; ++i) entry[i] = std::max(entry[i], tasks[i - 1].release_s + tasks[i - 1].service_time_s);
  std::vector<int> order(n + 1), dist(n + 1), time(n + 1), load(n + 1);
  for (std::size_t i = 1; i <= n; ++i) {
    order[i] = b.add_column(1.0, static_cast<double>(n), 0.0, false);
    dist[i] = b.add_column(0.0, length_bound, 0.0, false);
    time[i] = b.add_column(std::isfinite(entry[i]) ? std::min(entry[i], time_bound) : 0.0, time_bound, 0.0, false);
    load[i] = b.add_column(tasks[i - 1].demand_kg, total_demand, 0.0, false);
  }
  const int makespan = b.add_column(0.0, time_bound, objective == Objective::makespan ? 1.0 : 0.0, false);
  model.makespan_column = makespan;

  using Terms = std::vector<std::pair<int, double>>;
  const auto type_of = [&](const MilpArc& a) -> const VehicleType& { return instance.vehicle_types()[types[a.type_slot]]; };
  for (std::size_t j = 1; j <= n; ++j) {
    Terms in;  // every task entered once
    for (const MilpArc& a : arcs)
      if (a.to == j) in.push_back({a.column, 1.0});
    b.add_row(in, 1.0, 1.0);
    for (std::size_t slot = 0; slot < types.size(); ++slot) {  // left by the type that entered it
      Terms flow;
      for (const MilpArc& a : arcs)
        if (a.type_slot == slot && (a.to == j || a.from == j)) flow.push_back({a.column, a.to == j ? 1.0 : -1.0});
      b.add_row(flow, 0.0, 0.0);
    }
    // Load: at least the demand, at most the payload of the type that serves it.
    Terms cap{{load[j], 1.0}};
    for (const MilpArc& a : arcs)
      if (a.to == j) cap.push_back({a.column, -std::min(type_of(a).payload_kg, total_demand)});
    b.add_row(cap, -inf, 0.0);
  }
  for (std::size_t slot = 0; slot < types.size(); ++slot) {  // fleet counts
    Terms out;
    for (const MilpArc& a : arcs)
      if (a.type_slot == slot && a.from == 0) out.push_back({a.column, 1.0});
    b.add_row(out, -inf, instance.vehicle_types()[types[slot]].count);
  }
  // Accumulators along task-to-task arcs, summed over types (a task is entered by at most one arc).
  const double big_n = static_cast<double>(n);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= n; ++j) {
      if (i == j) continue;
      Terms mtz{{order[i], 1.0}, {order[j], -1.0}};
      Terms d{{dist[j], 1.0}, {dist[i], -1.0}};
      Terms t{{time[j], 1.0}, {time[i], -1.0}};
      Terms q{{load[j], 1.0}, {load[i], -1.0}};
      bool any = false;
      for (const MilpArc& a : arcs)
        if (a.from == i && a.to == j) {
          any = true;
          mtz.push_back({a.column, big_n});
          d.push_back({a.column, -(a.length_m + length_bound)});
          t.push_back({a.column, -(a.length_m / type_of(a).speed_mps + time_bound + tasks[j - 1].service_time_s)});
          q.push_back({a.column, -total_demand});
        }
      if (!any) continue;
      b.add_row(mtz, -inf, big_n - 1.0);
      b.add_row(d, -length_bound, inf);
      b.add_row(t, -time_bound, inf);
      b.add_row(q, tasks[j - 1].demand_kg - total_demand, inf);
    }
  for (std::size_t i = 1; i <= n; ++i)
    if (std::isfinite(exit[i])) b.add_row({{makespan, 1.0}, {time[i], -1.0}}, exit[i], inf);
  for (const MilpArc& a : arcs) {
    const VehicleType& type = type_of(a);
    const double len = a.length_m;
    if (a.from == 0) {  // the first leg
      b.add_row({{dist[a.to], 1.0}, {a.column, -len}}, 0.0, inf);
      const double ready = timed ? type.ready_s : 0.0;
      b.add_row({{time[a.to], 1.0}, {a.column, -(ready + len / type.speed_mps + tasks[a.to - 1].service_time_s)}}, 0.0, inf);
    } else if (a.to == 0) {  // the way home: range and makespan
      if (type.range_m < length_bound) b.add_row({{dist[a.from], 1.0}, {a.column, len + length_bound}}, -inf, type.range_m + length_bound);
      b.add_row({{makespan, 1.0}, {time[a.from], -1.0}, {a.column, -(len / type.speed_mps + time_bound)}}, -time_bound, inf);
    }
  }
  model.lp.messageHandler()->setLogLevel(0);
  b.load(model.lp);
  return model;
}

OsiClpSolverInterface tie_break_model(const MilpModel& model, Objective first, double held) {
  OsiClpSolverInterface second(model.lp);
  for (int c = 0; c < second.getNumCols(); ++c) second.setObjCoeff(c, 0.0);
  if (first == Objective::makespan) {
    second.setColUpper(model.makespan_column, held);
    for (const MilpArc& a : model.arcs) second.setObjCoeff(a.column, a.length_m);
  } else {
    std::vector<int> index;
    std::vector<double> value;
    for (const MilpArc& a : model.arcs) {
      index.push_back(a.column);
      value.push_back(a.length_m);
    }
    second.addRow(static_cast<int>(index.size()), index.data(), value.data(), -inf, held);
    second.setObjCoeff(model.makespan_column, 1.0);
  }
  return second;
}

std::vector<std::vector<std::size_t>> milp_routes(const MilpModel& model, const Instance& instance,
                                                  const std::vector<double>& x) {
  const std::size_t n = instance.num_tasks();
  std::vector<std::vector<std::size_t>> routes(instance.vehicles().size());
  std::vector<std::size_t> next_vehicle(model.types.size(), 0);
  for (const MilpArc& first : model.arcs) {
    if (first.from != 0 || x[static_cast<std::size_t>(first.column)] < 0.5) continue;
    std::vector<std::size_t> route;
    for (std::size_t at = first.to; at != 0 && route.size() <= n;) {
      route.push_back(at - 1);
      std::size_t next = 0;
      for (const MilpArc& a : model.arcs)
        if (a.type_slot == first.type_slot && a.from == at && x[static_cast<std::size_t>(a.column)] > 0.5) next = a.to;
      at = next;
    }
    std::size_t& v = next_vehicle[first.type_slot];
    while (v < instance.vehicles().size() && instance.vehicles()[v].type != model.types[first.type_slot]) ++v;
    if (v < instance.vehicles().size()) routes[v++] = std::move(route);
  }
  return routes;
}

}  // namespace rescueplan::exact
