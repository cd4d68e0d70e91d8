#include "heuristics/memetic/memetic.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>

#include <thread>

#include "heuristics/memetic/island.h"
#include "heuristics/route_score.h"
#include "heuristics/solve_result.h"

namespace rescueplan::heuristics::memetic {

namespace {

using Clock = std::chrono::steady_clock;

// The stop conditions of the whole run on {offspring, offspring since the best improved}.
Termination run_termination(const MemeticOptions& o, Clock::time_point start) {
  const Termination budget = o.max_iterations > 0 ? Termination::after_iterations(o.max_iterations) : Termination{};
  return budget || Termination::after_no_improvement(o.max_iterations_no_improvement) ||
         Termination::after_seconds(o.time_limit_s, start);
}

struct Outcome {
  std::vector<CurvePoint> curve;
  std::int64_t iterations = 0;
  double first_offspring_s = -1.0;
  int restarts = 0;
  std::string stop_reason;
  const Individual* best = nullptr;
  const Individual* best_infeasible = nullptr;
};

std::vector<CurvePoint> curve_of(const std::vector<IslandImprovement>& improvements, std::int64_t scale) {
  std::vector<CurvePoint> curve;
  for (const IslandImprovement& p : improvements)
    curve.push_back({p.time_s, p.iteration * scale, p.makespan_s, p.distance_m, p.latency_s});
  return curve;
}

// Several islands, each with its own data copy (the mission memo is not shared), generator and population,
// evolve in parallel for `migration_interval` offspring each; then, in island order, each takes a copy of
// the best feasible solution of all if it is better than its own. Every decision is made at these
// synchronisation points, from the offspring counts, so a run not stopped by the clock is the same for a
// given seed and number of islands.
class Archipelago {
 public:
  Archipelago(const SearchData& data, const MemeticOptions& o, Rng& rng, Clock::time_point start)
      : options_(o), start_(start) {
    const std::size_t n = static_cast<std::size_t>(o.islands);
    data_.reserve(n);
    rngs_.reserve(n);
    options_of_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      data_.push_back(data);
      rngs_.emplace_back(rng.next());
      // The initial individuals are shared out like the offspring budget, so that the islands together
      // spend on their random starts what one population would (at least one each).
      MemeticOptions own = o;
      const int count = static_cast<int>(n), k = static_cast<int>(i);
      own.initial_individuals = std::max(1, o.initial_individuals / count + (k < o.initial_individuals % count));
      options_of_.push_back(own);
    }
    for (std::size_t i = 0; i < n; ++i)
      islands_.push_back(std::make_unique<Island>(data_[i], options_of_[i], rngs_[i], start));
  }

  Outcome run() {
    const std::size_t n = islands_.size();
    const Termination clock = Termination::after_seconds(options_.time_limit_s, start_);
    // The offspring budget is shared out, the first islands taking the remainder.
    std::vector<std::int64_t> share(n, 0);
    if (options_.max_iterations > 0)
      for (std::size_t i = 0; i < n; ++i)
        share[i] = options_.max_iterations / static_cast<std::int64_t>(n) +
                   (static_cast<std::int64_t>(i) < options_.max_iterations % static_cast<std::int64_t>(n));
    std::vector<std::string> reasons(n);
    std::int64_t since_best = 0;  // offspring of all islands since the best of all improved, per round
    std::optional<double> best_cost;
    Outcome out;
    for (std::int64_t round = 1;; ++round) {
      std::vector<std::thread> workers;
      // An exception in a worker would end the process; it is carried to this thread and thrown here.
      std::vector<std::exception_ptr> failures(n);
      auto evolve = [&](std::size_t i) {
        try {
          std::int64_t until = round * options_.migration_interval;
          if (options_.max_iterations > 0) until = std::min(until, share[i]);
          reasons[i] = islands_[i]->evolve(clock || Termination::after_iterations(until, "round"));
        } catch (...) {
          failures[i] = std::current_exception();
        }
      };
      const std::int64_t before = total_iterations();
      for (std::size_t i = 1; i < n; ++i) workers.emplace_back(evolve, i);
      evolve(0);
      for (std::thread& w : workers) w.join();
      for (const std::exception_ptr& f : failures)
        if (f) std::rethrow_exception(f);

      const std::size_t leader = best_island();
      const bool improved = leader < n && (!best_cost || islands_[leader]->best_cost() < *best_cost - 1e-9);
      since_best = improved ? 0 : since_best + (total_iterations() - before);
      if (leader < n) best_cost = islands_[leader]->best_cost();

      if (std::find(reasons.begin(), reasons.end(), "time_limit") != reasons.end()) out.stop_reason = "time_limit";
      else if (std::all_of(reasons.begin(), reasons.end(), [](const std::string& r) { return r == "no_split"; }))
        out.stop_reason = "no_split";
      else if (options_.max_iterations > 0 && total_iterations() >= options_.max_iterations) out.stop_reason = "max_iterations";
      else if (options_.max_iterations_no_improvement > 0 && since_best >= options_.max_iterations_no_improvement)
        out.stop_reason = "no_improvement";
      if (!out.stop_reason.empty()) break;
      if (leader < n)
        for (std::size_t i = 0; i < n; ++i)
          if (i != leader && (!islands_[i]->best() || islands_[i]->best_cost() > *best_cost + 1e-9))
            islands_[i]->receive(*islands_[leader]->best());
    }

    for (const auto& island : islands_) {
      out.iterations += island->iterations();
      out.restarts += island->restarts();
      if (island->first_offspring_s() >= 0.0 && (out.first_offspring_s < 0.0 || island->first_offspring_s() < out.first_offspring_s))
        out.first_offspring_s = island->first_offspring_s();
    }
    // The curve: the improvements of all islands in time order, those that improved on every earlier one.
    std::vector<CurvePoint> merged;
    for (const auto& island : islands_) {
      auto c = curve_of(island->improvements(), static_cast<std::int64_t>(n));
      merged.insert(merged.end(), c.begin(), c.end());
    }
    std::stable_sort(merged.begin(), merged.end(), [](const CurvePoint& a, const CurvePoint& b) { return a.time_s < b.time_s; });
    const CostEvaluator exact(options_.objective, options_.tie_weight, 0.0, 0.0);
    std::optional<double> running;
    for (const CurvePoint& p : merged) {
      const double c = exact.cost(p.makespan_s, p.total_distance_m, 0.0, p.weighted_latency_s);
      if (!running || c < *running - 1e-9) {
        running = c;
        out.curve.push_back(p);
      }
    }
    const std::size_t leader = best_island();
    if (leader < n) out.best = &*islands_[leader]->best();
    for (const auto& island : islands_)
      if (!out.best && island->best_infeasible() &&
          (!out.best_infeasible || island->best_infeasible_cost() < infeasible_cost_))
        out.best_infeasible = &*island->best_infeasible(), infeasible_cost_ = island->best_infeasible_cost();
    return out;
  }

 private:
  std::int64_t total_iterations() const {
    std::int64_t t = 0;
    for (const auto& island : islands_) t += island->iterations();
    return t;
  }
  // The island with the best feasible solution (the first of equals), or islands_.size() when none has one.
  std::size_t best_island() const {
    std::size_t leader = islands_.size();
    for (std::size_t i = 0; i < islands_.size(); ++i)
      if (islands_[i]->best() && (leader == islands_.size() || islands_[i]->best_cost() < islands_[leader]->best_cost() - 1e-9))
        leader = i;
    return leader;
  }

  const MemeticOptions& options_;
  Clock::time_point start_;
  std::vector<SearchData> data_;
  std::vector<Rng> rngs_;
  std::vector<MemeticOptions> options_of_;  // per island
  std::vector<std::unique_ptr<Island>> islands_;
  double infeasible_cost_ = 0.0;
};

}  // namespace

MemeticResult run_memetic(const Instance& instance, const TravelMatrices& travel, const MemeticOptions& options, Rng& rng) {
  if (std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("memetic: " + why);
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  const std::optional<Objective> mission =
      needs_mission_timing(instance, options.objective) ? std::optional(options.objective) : std::nullopt;
  const SearchData data(instance, travel, options.granular_neighbours, mission);

  MemeticResult out;
  const Individual* chosen = nullptr;
  // One island runs in this thread on the caller's generator, as the solver did before islands existed.
  std::optional<Island> single;
  std::optional<Archipelago> archipelago;
  if (options.islands == 1) {
    single.emplace(data, options, rng, start);
    out.stop_reason = single->evolve(run_termination(options, start));
    out.curve = curve_of(single->improvements(), 1);
    out.iterations = single->iterations();
    out.first_offspring_s = single->first_offspring_s();
    out.restarts = single->restarts();
    chosen = single->best() ? &*single->best() : single->best_infeasible() ? &*single->best_infeasible() : nullptr;
  } else {
    archipelago.emplace(data, options, rng, start);
    Outcome o = archipelago->run();
    out.stop_reason = o.stop_reason;
    out.curve = std::move(o.curve);
    out.iterations = o.iterations;
    out.first_offspring_s = o.first_offspring_s;
    out.restarts = o.restarts;
    chosen = o.best ? o.best : o.best_infeasible;
  }

  MethodRecord method;
  set_method(method, "allocation", std::string("memetic"));
  options.record(method, "memetic.");
  set_method(method, "stop_reason", out.stop_reason);
  set_method(method, "memetic.iterations", out.iterations);
  set_method(method, "memetic.restarts", std::int64_t{out.restarts});

  Routes routes(instance.vehicles().size());
  if (chosen)
    for (std::size_t v = 0; v < routes.size(); ++v)
      for (std::size_t node : chosen->routes[v]) routes[v].push_back(node - 1);
  const std::string context = chosen ? "" : "memetic: no giant tour could be split onto the fleet";
  out.result = make_solve_result(instance, travel, std::move(routes), std::move(method), elapsed(), context, options.objective);
  if (out.result.status == PlanStatus::infeasible && out.stop_reason == "time_limit") out.result.status = PlanStatus::timeout;
  return out;
}

SolveResult solve_memetic(const Instance& instance, const TravelMatrices& travel, const MemeticOptions& options, Rng& rng) {
  return run_memetic(instance, travel, options, rng).result;
}

}  // namespace rescueplan::heuristics::memetic
