#include "heuristics/genetic_algorithm.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "formulation/termination.h"
#include "heuristics/chromosome.h"
#include "heuristics/pmx.h"
#include "heuristics/relocate_task.h"
#include "heuristics/repair.h"
#include "heuristics/reverse_within_route.h"
#include "heuristics/solve_result.h"
#include "heuristics/swap_between_vehicles.h"

namespace rescueplan::heuristics {
namespace {

using Clock = std::chrono::steady_clock;

struct Individual {
  Routes routes;
  double fitness = 0.0;
};

// What distinguishes the EGA from the GA; zero for the standard GA.
struct Enhancements {
  double alpha = 0.0;
  double elite_percent = 0.0;
};

class Evolution {
 public:
  Evolution(const Instance& instance, const TravelMatrices& travel, const GaOptions& options, Rng& rng)
      : instance_(instance), travel_(travel), options_(options), rng_(rng) {}

  Individual make(Routes routes) {
    if (options_.repair) repair_routes(instance_, travel_, routes);
    ++evaluations_;
    const double f = penalised_fitness(instance_, travel_, routes, options_.objective, options_.penalties);
    return {std::move(routes), f};
  }

  Individual random_individual() {
    const std::size_t n = instance_.num_tasks(), v = instance_.vehicles().size();
    return make(decode_genes(random_genes(n, v, rng_), n, v));
  }

  // k draws with replacement; the fittest wins (ties: the earlier draw).
  const Individual& tournament(const std::vector<Individual>& population) {
    std::size_t best = rng_.below(static_cast<std::uint64_t>(population.size()));
    for (int k = 1; k < options_.tournament_size; ++k) {
      const std::size_t c = rng_.below(static_cast<std::uint64_t>(population.size()));
      if (population[c].fitness < population[best].fitness) best = c;
    }
    return population[best];
  }

  // One of the three mutations, uniformly; when it does not apply, the next one in turn.
  void mutate(Routes& routes) {
    const int first = rng_.below(3);
    for (int k = 0; k < 3; ++k) {
      const int op = (first + k) % 3;
      const bool done = op == 0 ? SwapBetweenVehicles::apply(routes, rng_)
                        : op == 1 ? RelocateTask::apply(routes, rng_)
                                  : ReverseWithinRoute::apply(routes, rng_);
      if (done) return;
    }
  }

  std::int64_t evaluations() const { return evaluations_; }

 private:
  const Instance& instance_;
  const TravelMatrices& travel_;
  const GaOptions& options_;
  Rng& rng_;
  std::int64_t evaluations_ = 0;
};

std::size_t fittest(const std::vector<Individual>& population) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < population.size(); ++i)
    if (population[i].fitness < population[best].fitness) best = i;
  return best;
}

EvolutionResult evolve(const Instance& instance, const TravelMatrices& travel, const GaOptions& options,
                       const Enhancements& enhancements, MethodRecord method, Rng& rng) {
  const auto start = Clock::now();
  const auto elapsed_s = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const std::size_t n = instance.num_tasks(), num_vehicles = instance.vehicles().size();
  const auto size = static_cast<std::size_t>(options.population);
  const std::size_t elites =
      enhancements.elite_percent > 0.0
          ? std::clamp<std::size_t>(static_cast<std::size_t>(std::round(enhancements.elite_percent / 100.0 * options.population)),
                                    1, size - 1)
          : 0;

  Evolution evolution(instance, travel, options, rng);
  std::vector<Individual> population;
  population.reserve(size);
  for (std::size_t i = 0; i < size; ++i) population.push_back(evolution.random_individual());

  EvolutionResult out;
  Individual best = population[fittest(population)];
  out.convergence.push_back(best.fitness);
  out.generation_best.push_back(best.fitness);
  int since_improvement = 0;

  const StopCondition& stop = options.stop;
  // Asked between generations only, so the clock can end a run, never change one.
  const Termination termination = Termination::after_no_improvement(stop.stall_generations, "stall") ||
                                  Termination::after_iterations(stop.max_generations, "max_generations") ||
                                  Termination::after_seconds(stop.time_limit_s, start);
  for (int g = 1;; ++g) {
    if (auto why = termination.reason({g - 1, since_improvement})) {
      out.stop_reason = *why;
      break;
    }
    const double mu = adaptive_mutation_rate(options.mutation_rate, enhancements.alpha, g, stop.max_generations);

    std::vector<Individual> next;
    next.reserve(size);
    if (elites > 0) {
      std::vector<std::size_t> order(population.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return population[a].fitness < population[b].fitness; });
      for (std::size_t e = 0; e < elites; ++e) next.push_back(population[order[e]]);
    }
    while (next.size() < size) {
      const Individual& p1 = evolution.tournament(population);
      const Individual& p2 = evolution.tournament(population);
      Routes c1 = p1.routes, c2 = p2.routes;
      if (rng.bernoulli(options.crossover_rate)) {
        auto [g1, g2] = pmx_crossover(encode_routes(p1.routes, n), encode_routes(p2.routes, n), rng);
        c1 = decode_genes(g1, n, num_vehicles);
        c2 = decode_genes(g2, n, num_vehicles);
      }
      for (Routes* child : {&c1, &c2}) {
        if (next.size() >= size) break;
        if (rng.bernoulli(mu)) evolution.mutate(*child);
        next.push_back(evolution.make(std::move(*child)));
      }
    }
    population = std::move(next);

    const Individual& generation_best = population[fittest(population)];
    out.generation_best.push_back(generation_best.fitness);
    if (generation_best.fitness < best.fitness) {
      best = generation_best;
      since_improvement = 0;
    } else {
      ++since_improvement;
    }
    out.convergence.push_back(best.fitness);
    out.generations = g;
  }

  out.evaluations = evolution.evaluations();
  set_method(method, "generations_run", std::int64_t{out.generations});
  set_method(method, "stop_reason", out.stop_reason);
  out.result = make_solve_result(instance, travel, std::move(best.routes), std::move(method), elapsed_s(), "",
                               options.objective);
  if (out.result.status == PlanStatus::infeasible && out.stop_reason == "time_limit") {
    out.result.status = PlanStatus::timeout;
    out.result.reason = fmt::format("time limit {:g} s hit after {} generations; best: {}", stop.time_limit_s,
                                    out.generations, out.result.reason);
  }
  return out;
}

}  // namespace

double adaptive_mutation_rate(double mu0, double alpha, int generation, int max_generations) {
  if (max_generations <= 0) return mu0;
  return mu0 * std::exp(-alpha * static_cast<double>(generation) / static_cast<double>(max_generations));
}

EvolutionResult allocate_ga(const Instance& instance, const TravelMatrices& travel, const GaOptions& options, Rng& rng) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("GA: " + why);
  MethodRecord method{{"allocation", std::string("ga")}};
  options.record(method, "ga.");
  return evolve(instance, travel, options, {}, std::move(method), rng);
}

EvolutionResult allocate_ega(const Instance& instance, const TravelMatrices& travel, const EgaOptions& options, Rng& rng) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument("EGA: " + why);
  MethodRecord method{{"allocation", std::string("ega")}};
  options.record(method, "ega.");
  return evolve(instance, travel, options.ga, {options.alpha, options.elite_percent}, std::move(method), rng);
}

}  // namespace rescueplan::heuristics
