#include "formulation/exact/milp.h"

#include <CbcModel.hpp>
#include <CbcSolver.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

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
  std::size_t num_columns() const { return cost_.size(); }

 private:
  std::vector<double> col_lo_, col_hi_, cost_, row_lo_, row_hi_;
  std::vector<bool> integer_;
  std::vector<CoinPackedVector> rows_;
};

struct Arc {
  std::size_t type_slot, from, to;  // matrix indices, 0 the base
  int column;
};

struct CbcRun {
  bool has_solution = false, proven_optimal = false, proven_infeasible = false;
  std::vector<double> solution;
  double objective = inf, bound = -inf, root = -inf;
  int nodes = 0;
};

CbcRun run_cbc(const OsiClpSolverInterface& lp, double seconds, int log_level) {
  CbcRun run;
  OsiClpSolverInterface root(lp);
  root.messageHandler()->setLogLevel(0);
  root.initialSolve();
  if (root.isProvenOptimal()) run.root = root.getObjValue();
  CbcModel model(lp);
  CbcSolverUsefulData data;
  CbcMain0(model, data);
  model.setLogLevel(log_level);
  const std::string sec = fmt::format("{:.3f}", std::max(seconds, 0.001));
  const std::string log = std::to_string(log_level);
  const char* argv[] = {"rescueplan", "-timeMode", "elapsed", "-sec", sec.c_str(), "-log", log.c_str(), "-solve", "-quit"};
  CbcMain1(9, argv, model, [](CbcModel*, int) { return 0; }, data);
  run.proven_optimal = model.isProvenOptimal();
  run.proven_infeasible = model.isProvenInfeasible();
  run.nodes = model.getNodeCount();
  run.bound = model.getBestPossibleObjValue();
  if (const double* x = model.bestSolution(); x != nullptr) {
    run.has_solution = true;
    run.solution.assign(x, x + model.getNumCols());
    run.objective = model.getObjValue();
  }
  if (run.proven_optimal && run.has_solution) run.bound = std::max(run.bound, run.objective - 1e-9 * std::abs(run.objective));
  return run;
}

}  // namespace

std::string MilpOptions::invalid_reason() const {
  if (!(time_limit_s > 0.0)) return fmt::format("time_limit_s must be > 0, got {}", time_limit_s);
  if (log_level < 0) return fmt::format("log_level must be >= 0, got {}", log_level);
  return {};
}

MilpResult solve_milp(const Instance& instance, const TravelMatrices& travel, const MilpOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("MILP: " + why);
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  MilpResult result;
  SolveResult& solve = result.solve;
  set_method(solve.method, "allocation", std::string("milp-cbc"));
  set_method(solve.method, "objective", std::string(to_string(options.objective)));
  set_method(solve.method, "time_limit_s", options.time_limit_s);
  solve.assignment.routes.assign(instance.vehicles().size(), {});
  const std::size_t n = instance.num_tasks();
  const auto& tasks = instance.tasks();

  // The types that take part, and bounds for the big-M constants.
  std::vector<std::size_t> types;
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
  const double time_bound = length_bound / slowest + total_service;

  ModelBuilder b;
  std::vector<Arc> arcs;
  for (std::size_t slot = 0; slot < types.size(); ++slot) {
    const VehicleType& type = instance.vehicle_types()[types[slot]];
    const DistanceMatrix& m = travel.of(type.kind);
    const auto carries = [&](std::size_t i) { return i == 0 || tasks[i - 1].demand_kg <= type.payload_kg; };
    for (std::size_t i = 0; i <= n; ++i)
      for (std::size_t j = 0; j <= n; ++j)
        if (i != j && m.reachable(i, j) && carries(i) && carries(j))
          arcs.push_back({slot, i, j, b.add_column(0.0, 1.0, options.objective == Objective::distance ? m(i, j) : 0.0, true)});
  }
  // Valid tightenings, for any matrix: task i is reached by some arc and left by some arc, so its time is at
  // least its cheapest entry plus service, and the makespan at least its time plus its cheapest exit.
  std::vector<double> entry(n + 1, inf), exit(n + 1, inf);
  for (const Arc& a : arcs) {
    const VehicleType& type = instance.vehicle_types()[types[a.type_slot]];
    const double leg = travel.of(type.kind)(a.from, a.to) / type.speed_mps;
    if (a.to != 0) entry[a.to] = std::min(entry[a.to], leg + tasks[a.to - 1].service_time_s);
    if (a.from != 0) exit[a.from] = std::min(exit[a.from], leg);
  }
  std::vector<int> order(n + 1), dist(n + 1), time(n + 1), load(n + 1);
  for (std::size_t i = 1; i <= n; ++i) {
    order[i] = b.add_column(1.0, static_cast<double>(n), 0.0, false);
    dist[i] = b.add_column(0.0, length_bound, 0.0, false);
    time[i] = b.add_column(std::isfinite(entry[i]) ? std::min(entry[i], time_bound) : 0.0, time_bound, 0.0, false);
    load[i] = b.add_column(tasks[i - 1].demand_kg, total_demand, 0.0, false);
  }
  const int makespan = b.add_column(0.0, time_bound, options.objective == Objective::makespan ? 1.0 : 0.0, false);

  using Terms = std::vector<std::pair<int, double>>;
  const auto type_of = [&](const Arc& a) -> const VehicleType& { return instance.vehicle_types()[types[a.type_slot]]; };
  const auto length_of = [&](const Arc& a) { return travel.of(type_of(a).kind)(a.from, a.to); };
  for (std::size_t j = 1; j <= n; ++j) {
    Terms in;  // every task entered once
    for (const Arc& a : arcs)
      if (a.to == j) in.push_back({a.column, 1.0});
    b.add_row(in, 1.0, 1.0);
    for (std::size_t slot = 0; slot < types.size(); ++slot) {  // left by the type that entered it
      Terms flow;
      for (const Arc& a : arcs)
        if (a.type_slot == slot && (a.to == j || a.from == j)) flow.push_back({a.column, a.to == j ? 1.0 : -1.0});
      b.add_row(flow, 0.0, 0.0);
    }
    // Load: at least the demand, at most the payload of the type that serves it.
    Terms cap{{load[j], 1.0}};
    for (const Arc& a : arcs)
      if (a.to == j) cap.push_back({a.column, -std::min(type_of(a).payload_kg, total_demand)});
    b.add_row(cap, -inf, 0.0);
  }
  for (std::size_t slot = 0; slot < types.size(); ++slot) {  // fleet counts
    Terms out;
    for (const Arc& a : arcs)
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
      for (const Arc& a : arcs)
        if (a.from == i && a.to == j) {
          any = true;
          mtz.push_back({a.column, big_n});
          d.push_back({a.column, -(length_of(a) + length_bound)});
          t.push_back({a.column, -(length_of(a) / type_of(a).speed_mps + time_bound + tasks[j - 1].service_time_s)});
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
  for (const Arc& a : arcs) {
    const VehicleType& type = type_of(a);
    const double len = length_of(a);
    if (a.from == 0) {  // the first leg
      b.add_row({{dist[a.to], 1.0}, {a.column, -len}}, 0.0, inf);
      b.add_row({{time[a.to], 1.0}, {a.column, -(len / type.speed_mps + tasks[a.to - 1].service_time_s)}}, 0.0, inf);
    } else if (a.to == 0) {  // the way home: range and makespan
      if (type.range_m < length_bound) b.add_row({{dist[a.from], 1.0}, {a.column, len + length_bound}}, -inf, type.range_m + length_bound);
      b.add_row({{makespan, 1.0}, {time[a.from], -1.0}, {a.column, -(len / type.speed_mps + time_bound)}}, -time_bound, inf);
    }
  }

  OsiClpSolverInterface lp;
  lp.messageHandler()->setLogLevel(0);
  b.load(lp);

  const auto finish = [&](PlanStatus status, std::string reason) {
    solve.status = status;
    solve.reason = std::move(reason);
    solve.cost = assignment_cost(instance, travel, solve.assignment);
    solve.runtime_s = elapsed();
    return result;
  };
  const auto extract = [&](const std::vector<double>& x) {
    solve.assignment.routes.assign(instance.vehicles().size(), {});
    std::vector<std::size_t> next_vehicle(types.size(), 0);
    for (const Arc& first : arcs) {
      if (first.from != 0 || x[static_cast<std::size_t>(first.column)] < 0.5) continue;
      std::vector<std::size_t> route;
      for (std::size_t at = first.to; at != 0 && route.size() <= n;) {
        route.push_back(at - 1);
        std::size_t next = 0;
        for (const Arc& a : arcs)
          if (a.type_slot == first.type_slot && a.from == at && x[static_cast<std::size_t>(a.column)] > 0.5) next = a.to;
        at = next;
      }
      std::size_t& v = next_vehicle[first.type_slot];
      while (v < instance.vehicles().size() && instance.vehicles()[v].type != types[first.type_slot]) ++v;
      if (v < instance.vehicles().size()) solve.assignment.routes[v++] = std::move(route);
    }
  };

  result.incumbent = inf;
  if (n == 0) return finish(PlanStatus::optimal, {});
  const CbcRun first = run_cbc(lp, options.time_limit_s, options.log_level);
  result.best_bound = first.bound;
  result.root_bound = first.root;
  result.nodes = first.nodes;
  if (!first.has_solution) {
    if (first.proven_infeasible) return finish(PlanStatus::infeasible, "CBC proved the MILP infeasible: no assignment respects payload, range and fleet");
    return finish(PlanStatus::timeout, fmt::format("no solution within {:g} s", options.time_limit_s));
  }
  result.incumbent = first.objective;
  extract(first.solution);
  if (!first.proven_optimal)
    return finish(PlanStatus::feasible, fmt::format("time limit: incumbent {:g}, bound {:g}", first.objective, first.bound));
  if (!options.tie_break) return finish(PlanStatus::optimal, {});

  // Phase two: hold the first objective at its optimum (to 1e-7 relative), minimise the other.
  OsiClpSolverInterface second(lp);
  const int cols = static_cast<int>(b.num_columns());
  std::vector<int> index;
  std::vector<double> value;
  for (int c = 0; c < cols; ++c) second.setObjCoeff(c, 0.0);
  const double held = first.objective + 1e-7 * std::max(1.0, std::abs(first.objective));
  if (options.objective == Objective::makespan) {
    second.setColUpper(makespan, held);
    for (const Arc& a : arcs) second.setObjCoeff(a.column, length_of(a));
  } else {
    for (const Arc& a : arcs) {
      index.push_back(a.column);
      value.push_back(length_of(a));
    }
    second.addRow(static_cast<int>(index.size()), index.data(), value.data(), -inf, held);
    second.setObjCoeff(makespan, 1.0);
  }
  const CbcRun tie = run_cbc(second, options.time_limit_s - elapsed(), options.log_level);
  if (tie.has_solution) extract(tie.solution);
  if (!tie.proven_optimal) return finish(PlanStatus::feasible, "first objective proven optimal; tie-break not proven within the time limit");
  return finish(PlanStatus::optimal, {});
}

}  // namespace rescueplan::exact
