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
#include "heuristics/memetic/spatial_order.h"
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

// `total` shared out among `parts` as evenly as it goes, the first parts taking the remainder.
template <class Int>
Int share_of(Int total, std::size_t parts, std::size_t part) {
  const Int n = static_cast<Int>(parts), k = static_cast<Int>(part);
  return total / n + (k < total % n ? 1 : 0);
}

// What the islands found together; for one island, exactly its own.
struct Collected {
  std::vector<CurvePoint> curve;
  std::int64_t iterations = 0;
  double first_offspring_s = -1.0;
  int restarts = 0;
  const Individual* chosen = nullptr;  // the best feasible solution, else the least-penalised infeasible one
};

// The island with the best feasible solution (the first of equals), or islands.size() when none has one.
std::size_t best_island(const std::vector<std::unique_ptr<Island>>& islands) {
  std::size_t leader = islands.size();
  for (std::size_t i = 0; i < islands.size(); ++i)
    if (islands[i]->best() && (leader == islands.size() || islands[i]->best_cost() < islands[leader]->best_cost() - 1e-9))
      leader = i;
  return leader;
}

Collected collect(const std::vector<std::unique_ptr<Island>>& islands, const MemeticOptions& o) {
  Collected out;
  for (const auto& island : islands) {
    out.iterations += island->iterations();
    out.restarts += island->restarts();
    if (island->first_offspring_s() >= 0.0 && (out.first_offspring_s < 0.0 || island->first_offspring_s() < out.first_offspring_s))
      out.first_offspring_s = island->first_offspring_s();
  }
  // The curve: the improvements of all islands in time order, those that improved on every earlier one; an
  // island's iteration counts stand for islands x its own.
  std::vector<CurvePoint> merged;
  for (const auto& island : islands)
    for (const IslandImprovement& p : island->improvements())
      merged.push_back({p.time_s, p.iteration * static_cast<std::int64_t>(islands.size()), p.makespan_s, p.distance_m, p.latency_s});
  std::stable_sort(merged.begin(), merged.end(), [](const CurvePoint& a, const CurvePoint& b) { return a.time_s < b.time_s; });
  const CostEvaluator exact(o.objective, o.tie_weight, 0.0, 0.0);
  std::optional<double> running;
  for (const CurvePoint& p : merged) {
    const double c = exact.cost(p.makespan_s, p.total_distance_m, 0.0, p.weighted_latency_s);
    if (!running || c < *running - 1e-9) {
      running = c;
      out.curve.push_back(p);
    }
  }
  if (const std::size_t leader = best_island(islands); leader < islands.size()) {
    out.chosen = &*islands[leader]->best();
    return out;
  }
  double infeasible_cost = 0.0;
  for (const auto& island : islands)
    if (island->best_infeasible() && (!out.chosen || island->best_infeasible_cost() < infeasible_cost)) {
      out.chosen = &*island->best_infeasible();
      infeasible_cost = island->best_infeasible_cost();
    }
  return out;
}

// Several islands, each with its own data copy (the mission scorer and score cache are not shared), generator and population,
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
      own.initial_individuals = std::max(1, share_of(o.initial_individuals, n, i));
      options_of_.push_back(own);
    }
    for (std::size_t i = 0; i < n; ++i)
      islands_.push_back(std::make_unique<Island>(data_[i], options_of_[i], rngs_[i], start));
  }

  const std::vector<std::unique_ptr<Island>>& islands() const { return islands_; }

  // Evolves the islands to the end of the run; returns the stop reason.
  std::string run() {
    const std::size_t n = islands_.size();
    const Termination clock = Termination::after_seconds(options_.time_limit_s, start_);
    std::vector<std::string> reasons(n);
    std::int64_t since_best = 0;  // offspring of all islands since the best of all improved, per round
    std::optional<double> best_cost;
    for (std::int64_t round = 1;; ++round) {
      std::vector<std::thread> workers;
      // An exception in a worker would end the process; it is carried to this thread and thrown here.
      std::vector<std::exception_ptr> failures(n);
      auto evolve = [&](std::size_t i) {
        try {
          std::int64_t until = round * options_.migration_interval;
          if (options_.max_iterations > 0) until = std::min(until, share_of(options_.max_iterations, n, i));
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

      const std::size_t leader = best_island(islands_);
      const bool improved = leader < n && (!best_cost || islands_[leader]->best_cost() < *best_cost - 1e-9);
      since_best = improved ? 0 : since_best + (total_iterations() - before);
      if (leader < n) best_cost = islands_[leader]->best_cost();

      if (std::find(reasons.begin(), reasons.end(), "time_limit") != reasons.end()) return "time_limit";
      if (std::all_of(reasons.begin(), reasons.end(), [](const std::string& r) { return r == "no_split"; })) return "no_split";
      if (options_.max_iterations > 0 && total_iterations() >= options_.max_iterations) return "max_iterations";
      if (options_.max_iterations_no_improvement > 0 && since_best >= options_.max_iterations_no_improvement)
        return "no_improvement";
      if (leader < n)
        for (std::size_t i = 0; i < n; ++i)
          if (i != leader && (!islands_[i]->best() || islands_[i]->best_cost() > *best_cost + 1e-9))
            islands_[i]->receive(*islands_[leader]->best());
    }
  }

 private:
  std::int64_t total_iterations() const {
    std::int64_t t = 0;
    for (const auto& island : islands_) t += island->iterations();
    return t;
  }

  const MemeticOptions& options_;
  Clock::time_point start_;
  std::vector<SearchData> data_;
  std::vector<Rng> rngs_;
  std::vector<MemeticOptions> options_of_;  // per island
  std::vector<std::unique_ptr<Island>> islands_;
};

// The search itself, on the instance as given: the chosen routes (task indices), or nothing when no giant tour
// could be split onto the fleet; the curve, counts and stop reason into `out`. `tie_rank`: SearchData's.
std::optional<Routes> search(const Instance& instance, const TravelMatrices& travel, const MemeticOptions& options,
                             Rng& rng, Clock::time_point start, MemeticResult& out,
                             std::span<const std::size_t> tie_rank = {}) {
  const std::optional<Objective> mission =
      needs_mission_timing(instance, options.objective) ? std::optional(options.objective) : std::nullopt;
  const SearchData data(instance, travel, options.granular_neighbours, mission, tie_rank);

  // One island runs in this thread on the caller's generator, as the solver did before islands existed.
  std::vector<std::unique_ptr<Island>> single;
  std::optional<Archipelago> archipelago;
  if (options.islands == 1) {
    // Threads for the batches: as many as a batch has offspring, within the hardware's, unless set.
    const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads = options.threads > 0 ? static_cast<std::size_t>(options.threads)
                                                    : std::min<std::size_t>(options.offspring_batch, hardware);
    single.push_back(std::make_unique<Island>(data, options, rng, start, threads));
    out.stop_reason = single.front()->evolve(run_termination(options, start));
  } else {
    archipelago.emplace(data, options, rng, start);
    out.stop_reason = archipelago->run();
  }
  const Collected found = collect(archipelago ? archipelago->islands() : single, options);
  out.curve = found.curve;
  out.iterations = found.iterations;
  out.first_offspring_s = found.first_offspring_s;
  out.restarts = found.restarts;
  if (!found.chosen) return std::nullopt;
  Routes routes(instance.vehicles().size());
  for (std::size_t v = 0; v < routes.size(); ++v)
    for (std::size_t node : found.chosen->routes[v]) routes[v].push_back(node - 1);
  return routes;
}

}  // namespace

MemeticResult run_memetic(const Instance& instance, const TravelMatrices& travel, const MemeticOptions& options, Rng& rng) {
  if (std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("memetic: " + why);
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  MemeticResult out;
  std::optional<Routes> found;
  if (instance.num_tasks() >= spatial_order_min_tasks) {
    const Reordered copy = reorder_tasks(instance, travel, hilbert_order(instance));
    // Equally close neighbours in the order of the instance's own numbering, so that the copy's neighbour
    // lists are the instance's, renumbered: by the curve's index every tie leaned one way along the curve.
    found = search(copy.instance, copy.travel, options, rng, start, out, copy.original_node);
    if (found)
      for (auto& route : *found)
        for (std::size_t& t : route) t = copy.original_node[t + 1] - 1;
  } else {
    found = search(instance, travel, options, rng, start, out);
  }

  MethodRecord method;
  set_method(method, "allocation", std::string("memetic"));
  options.record(method, "memetic.");
  set_method(method, "stop_reason", out.stop_reason);
  set_method(method, "memetic.iterations", out.iterations);
  set_method(method, "memetic.restarts", std::int64_t{out.restarts});
  const std::string context = found ? "" : "memetic: no giant tour could be split onto the fleet";
  Routes routes = found ? std::move(*found) : Routes(instance.vehicles().size());
  out.result = make_solve_result(instance, travel, std::move(routes), std::move(method), elapsed(), context, options.objective);
  if (out.result.status == PlanStatus::infeasible && out.stop_reason == "time_limit") out.result.status = PlanStatus::timeout;
  return out;
}

SolveResult solve_memetic(const Instance& instance, const TravelMatrices& travel, const MemeticOptions& options, Rng& rng) {
  return run_memetic(instance, travel, options, rng).result;
}

}  // namespace rescueplan::heuristics::memetic
