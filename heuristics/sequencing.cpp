#include "heuristics/sequencing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "formulation/route_cost.h"
#include "formulation/termination.h"
#include "heuristics/random_keys.h"
#include "heuristics/route_score.h"
#include "heuristics/routes.h"
#include "heuristics/solve_result.h"

namespace rescueplan::heuristics {
namespace {

std::vector<std::size_t> apply_order(std::span<const std::size_t> route, const std::vector<std::size_t>& order) {
  std::vector<std::size_t> tasks(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) tasks[k] = route[order[k]];
  return tasks;
}

bool past(const std::optional<std::chrono::steady_clock::time_point>& deadline) {
  return deadline && std::chrono::steady_clock::now() >= *deadline;
}

// A route's evaluation budget, the weight of its share of the time left under a deadline.
double budget_weight(std::size_t tasks) { return tasks < 2 ? 0.0 : static_cast<double>(tasks) * static_cast<double>(tasks); }

}  // namespace

std::string SequencingOptions::invalid_reason() const {
  if (!(sigma0 > 0.0) || !std::isfinite(sigma0)) return "sigma0 must be finite and > 0";
  if (restarts < 0) return fmt::format("restarts must be >= 0, got {}", restarts);
  if (population_growth < 1 || population_growth > 16) return "population_growth must be in [1, 16]";
  if (evaluations_per_task2 < 1) return "evaluations_per_task2 must be >= 1";
  return cmaes.invalid_reason();
}

void SequencingOptions::record(MethodRecord& method, const std::string& prefix) const {
  if (seed >= 0) set_method(method, "seed", seed);
  set_method(method, prefix + "sigma0", sigma0);
  set_method(method, prefix + "restarts", std::int64_t{restarts});
  set_method(method, prefix + "population_growth", std::int64_t{population_growth});
  set_method(method, prefix + "evaluations_per_task2", evaluations_per_task2);
  set_method(method, prefix + "lambda", std::int64_t{cmaes.lambda});
  set_method(method, prefix + "mu", std::int64_t{cmaes.mu});
  set_method(method, prefix + "tolfun", cmaes.tolfun);
  set_method(method, prefix + "tolx", cmaes.tolx);
  set_method(method, prefix + "max_condition", cmaes.max_condition);
  set_method(method, prefix + "flat_fitness_escape", cmaes.flat_fitness_escape);
}

RouteSequence sequence_route(const DistanceMatrix& m, std::span<const std::size_t> route,
                             const SequencingOptions& options, Rng& rng) {
  return sequence_route_by([&m](std::span<const std::size_t> order) { return route_length(m, order); }, route, options,
                           rng);
}

RouteSequence sequence_route_by(const OrderCost& cost, std::span<const std::size_t> route,
                                const SequencingOptions& options, Rng& rng) {
  RouteSequence out;
  out.tasks.assign(route.begin(), route.end());
  out.length_before = out.length_after = cost(route);
  const std::size_t n = route.size();
  if (n < 2) return out;

  const auto nd = static_cast<std::int64_t>(n);
  const std::int64_t budget = options.evaluations_per_task2 * nd * nd;
  const Termination spent = Termination::after_iterations(budget, "max_evaluations");
  Progress progress;  // iterations: evaluations over all restarts
  double best_length = out.length_before;
  std::vector<std::size_t> best_order;
  const std::vector<double> start = identity_keys(n);
  int lambda = options.cmaes.lambda;
  for (int run = 0; run <= options.restarts && !spent(progress) && !out.stopped_by_deadline; ++run) {
    Eigen::VectorXd x0(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) x0[static_cast<Eigen::Index>(i)] = run == 0 ? start[i] : rng.uniform();
    CmaesOptions cmaes = options.cmaes;
    cmaes.lambda = lambda;
    cmaes.max_evaluations = budget - progress.iterations;
    CmaEs es(x0, options.sigma0, cmaes, rng);
    std::vector<double> fitness;
    while (!es.stopped()) {
      if (past(options.deadline)) {
        out.stopped_by_deadline = true;
        break;
      }
      const auto& xs = es.ask();
      fitness.clear();
      for (const auto& x : xs) {
        const std::vector<std::size_t> order = decode_random_keys(std::span<const double>(x.data(), n));
        const double length = cost(apply_order(route, order));
        if (length < best_length) {
          best_length = length;
          best_order = order;
        }
        fitness.push_back(length);
      }
      es.tell(fitness);
    }
    progress.iterations += es.evaluations();
    out.evaluations += es.evaluations();
    lambda = options.population_growth * es.lambda();
  }
  if (!best_order.empty() && best_length < out.length_before) {
    out.tasks = apply_order(route, best_order);
    out.length_after = cost(out.tasks);
  }
  return out;
}

SequencingResult sequence_with_cmaes(const Instance& instance, const TravelMatrices& travel, const Assignment& assignment,
                                     const SequencingOptions& options, Rng& rng) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("sequencing: " + why);
  if (assignment.routes.size() != instance.vehicles().size())
    throw std::invalid_argument(fmt::format("sequencing: {} routes for {} vehicles", assignment.routes.size(),
                                            instance.vehicles().size()));
  const auto start = std::chrono::steady_clock::now();
  SequencingResult out;
  out.assignment.routes.resize(assignment.routes.size());
  const bool mission = needs_mission_timing(instance, options.objective);
  double weight_left = 0.0;
  for (const auto& route : assignment.routes) weight_left += budget_weight(route.size());
  for (std::size_t v = 0; v < assignment.routes.size(); ++v) {
    Rng route_rng(rng.next());
    SequencingOptions route_options = options;
    const double weight = budget_weight(assignment.routes[v].size());
    if (options.deadline && weight > 0.0) {
      // This route's share of the time left, so that a long first route cannot starve the others.
      const auto now = std::chrono::steady_clock::now();
      const auto left = std::max(*options.deadline - now, std::chrono::steady_clock::duration::zero());
      route_options.deadline = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(left * (weight / weight_left));
      weight_left -= weight;
    }
    const DistanceMatrix& m = matrix_of(instance, travel, v);
    const VehicleType& type = type_of(instance, v);
    const OrderCost mission_cost = [&](std::span<const std::size_t> order) {
      const RouteScore score = score_route(instance, type, m, order, options.objective, Penalties{});
      return route_objective(score.schedule, options.objective) + score.penalty;
    };
    out.routes.push_back(mission ? sequence_route_by(mission_cost, assignment.routes[v], route_options, route_rng)
                                 : sequence_route(m, assignment.routes[v], route_options, route_rng));
    out.assignment.routes[v] = out.routes.back().tasks;
    out.evaluations += out.routes.back().evaluations;
    out.routes_stopped_by_deadline += out.routes.back().stopped_by_deadline;
  }
  out.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

SolveResult sequence_solution(const Instance& instance, const TravelMatrices& travel, const SolveResult& result,
                              const SequencingOptions& options, Rng& rng) {
  SequencingResult sequenced = sequence_with_cmaes(instance, travel, result.assignment, options, rng);
  MethodRecord method = result.method;
  set_method(method, "sequencing", std::string("cmaes"));
  options.record(method, "cmaes.");
  set_method(method, "cmaes.evaluations_run", sequenced.evaluations);
  if (sequenced.routes_stopped_by_deadline > 0)
    set_method(method, "cmaes.routes_stopped_by_time_limit", static_cast<std::int64_t>(sequenced.routes_stopped_by_deadline));
  SolveResult out = make_solve_result(instance, travel, std::move(sequenced.assignment.routes), std::move(method),
                                      result.runtime_s + sequenced.runtime_s, "", options.objective);
  if (result.status == PlanStatus::timeout && out.status == PlanStatus::infeasible) {
    out.status = result.status;
    out.reason = result.reason;
  }
  return out;
}

}  // namespace rescueplan::heuristics
