#include "heuristics/memetic/memetic.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "heuristics/memetic/crossover.h"
#include "heuristics/memetic/local_search.h"
#include "heuristics/memetic/population.h"
#include "heuristics/memetic/split.h"
#include "heuristics/route_score.h"
#include "heuristics/solve_result.h"

namespace rescueplan::heuristics::memetic {

namespace {

using Clock = std::chrono::steady_clock;

// Adapts the penalty weights towards a target share of feasible local-search outcomes (HGS-CVRP).
class PenaltyManager {
 public:
  PenaltyManager(const SearchData& data, const MemeticOptions& o) : target_(o.target_feasible) {
    // Cost units per metre: 1 for distance, the slowest vehicle's seconds per metre for makespan; a kg over
    // payload initially costs a round trip to the farthest task per heaviest demand (HGS: maxDist/maxDemand).
    // Latency: a metre of delay costs the slowest vehicle's seconds per metre for the most urgent task.
    unit_ = o.objective == Objective::distance ? 1.0 : 1.0 / data.min_speed();
    if (o.objective == Objective::latency) unit_ *= std::max(data.max_priority(), 1.0);
    range_weight_ = unit_;
    const double demand = data.max_demand() > 0.0 ? data.max_demand() : 1.0;
    load_weight_ = std::clamp(2.0 * unit_ * data.max_distance() / demand, 0.1 * unit_, 1e5 * unit_);
  }
  CostEvaluator evaluator(Objective objective, double tie_weight, double factor = 1.0) const {
    return CostEvaluator(objective, tie_weight, factor * load_weight_, factor * range_weight_);
  }
  void record(const SearchSolution& s) {
    load_ok_ += s.load_excess() <= 0.0;
    range_ok_ += s.range_excess() <= 0.0;
    ++count_;
  }
  void update() {
    if (count_ == 0) return;
    auto adapt = [&](double& w, int ok) {
      const double share = static_cast<double>(ok) / static_cast<double>(count_);
      if (share < target_ - 0.05) w *= 1.2;
      else if (share > target_ + 0.05) w *= 0.85;
      w = std::clamp(w, 1e-3 * unit_, 1e6 * unit_);
    };
    adapt(load_weight_, load_ok_);
    adapt(range_weight_, range_ok_);
    load_ok_ = range_ok_ = count_ = 0;
  }

 private:
  double target_, unit_ = 1.0, load_weight_ = 1.0, range_weight_ = 1.0;
  int load_ok_ = 0, range_ok_ = 0, count_ = 0;
};

}  // namespace

MemeticResult run_memetic(const Instance& instance, const TravelMatrices& travel, const MemeticOptions& options, Rng& rng) {
  if (std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("memetic: " + why);
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  const std::optional<Objective> mission =
      needs_mission_timing(instance, options.objective) ? std::optional(options.objective) : std::nullopt;
  const SearchData data(instance, travel, options.granular_neighbours, mission);
  PenaltyManager penalties(data, options);
  const LocalSearchOptions ls_options{options.held_karp_max_tasks, options.swap_star};
  const CostEvaluator exact(options.objective, options.tie_weight, 0.0, 0.0);  // compares feasible solutions
  Population population({options.min_population, options.generation_size, options.elite, options.close});

  MemeticResult out;
  std::optional<Individual> best, best_infeasible;
  double best_infeasible_cost = 0.0;
  std::int64_t since_best = 0, since_restart_best = 0;
  std::optional<double> restart_best;
  std::int64_t educated = 0;  // local searches run, for the penalty updates

  // The clock alone also bounds every local search (the offspring counts cannot change inside one).
  const Termination clock = Termination::after_seconds(options.time_limit_s, start);
  const Termination budget = options.max_iterations > 0 ? Termination::after_iterations(options.max_iterations) : Termination{};
  const Termination termination = budget ||
                                  Termination::after_no_improvement(options.max_iterations_no_improvement) || clock;
  auto stop = [&]() -> bool {
    if (!out.stop_reason.empty()) return true;
    if (auto why = termination.reason({out.iterations, since_best})) out.stop_reason = *why;
    return !out.stop_reason.empty();
  };

  // Local search, repair, and bookkeeping for one decoded tour.
  auto educate = [&](const std::vector<std::size_t>& tour) {
    const CostEvaluator ce = penalties.evaluator(options.objective, options.tie_weight);
    auto routes = split_giant_tour(data, ce, tour);
    if (!routes) return;
    SearchSolution s(data, *routes);
    local_search(s, ce, ls_options, rng, clock);
    penalties.record(s);
    if (++educated % options.penalty_update_interval == 0) penalties.update();
    std::vector<SearchSolution> outcomes{s};
    if (!s.feasible() && rng.bernoulli(options.repair_probability)) {
      SearchSolution repaired = s;
      for (double factor : {10.0, 100.0}) {
        local_search(repaired, penalties.evaluator(options.objective, options.tie_weight, factor), ls_options, rng, clock);
        if (repaired.feasible() || clock({})) break;
      }
      if (repaired.feasible()) outcomes.push_back(std::move(repaired));
    }
    for (const SearchSolution& o : outcomes) {
      auto ind = std::make_unique<Individual>(o);
      if (ind->feasible) {
        const double c = ind->cost(exact);
        if (!restart_best || c < *restart_best - 1e-9) {
          restart_best = c;
          since_restart_best = -1;
        }
        if (!best || c < best->cost(exact) - 1e-9) {
          best = *ind;
          since_best = -1;
          out.curve.push_back({elapsed(), out.iterations, ind->makespan_s, ind->distance_m, ind->latency_s});
        }
      } else {
        const double c = ind->cost(ce);
        if (!best_infeasible || c < best_infeasible_cost) {
          best_infeasible = *ind;
          best_infeasible_cost = c;
        }
      }
      population.add(std::move(ind), ce);
    }
  };

  // The random giant tours of a (re)start: initial_batch of them before the first offspring, the rest one
  // after each offspring, so that at 1,000 tasks (a quarter of a second per search from a random tour) the
  // crossover starts within a second instead of after the whole initial population.
  std::vector<std::size_t> tour(data.num_tasks());
  std::iota(tour.begin(), tour.end(), std::size_t{1});
  int random_left = 0;
  auto educate_random = [&] {
    rng.shuffle(tour);
    educate(tour);
    --random_left;
  };
  auto initialise = [&] {
    random_left = options.initial_individuals;
    const int batch = std::min(options.initial_individuals, options.initial_batch);
    for (int k = 0; k < batch && !stop(); ++k) educate_random();
    while (population.size() == 0 && random_left > 0 && !stop()) educate_random();  // no split yet
  };

  initialise();
  while (population.size() > 0 && !stop()) {
    const CostEvaluator ce = penalties.evaluator(options.objective, options.tie_weight);
    const Individual& p1 = population.select_parent(ce, rng);
    const Individual& p2 = population.select_parent(ce, rng);
    const std::vector<std::size_t> child = order_crossover(p1.giant, p2.giant, rng);
    if (++out.iterations == 1) out.first_offspring_s = elapsed();
    ++since_best;
    ++since_restart_best;
    educate(child);
    if (random_left > 0 && !stop()) educate_random();
    if (options.restart_after > 0 && since_restart_best >= options.restart_after) {
      population.clear();
      restart_best.reset();
      since_restart_best = 0;
      ++out.restarts;
      initialise();
    }
  }
  if (out.stop_reason.empty()) out.stop_reason = population.size() == 0 ? "no_split" : "max_iterations";

  MethodRecord method;
  set_method(method, "allocation", std::string("memetic"));
  options.record(method, "memetic.");
  set_method(method, "stop_reason", out.stop_reason);
  set_method(method, "memetic.iterations", out.iterations);
  set_method(method, "memetic.restarts", std::int64_t{out.restarts});

  const Individual* chosen = best ? &*best : best_infeasible ? &*best_infeasible : nullptr;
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
