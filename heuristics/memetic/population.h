#pragma once
// The memetic solver's population (HGS-CVRP, Vidal 2022): a feasible and an infeasible subpopulation, each
// kept between mu and mu + lambda individuals; survivors and parents chosen by biased fitness
//   fitness rank / (size - 1) + (1 - elite / size) * diversity rank / (size - 1),
// diversity the mean broken-pairs distance to the `close` nearest individuals. The broken-pairs distance of
// two solutions is the share of tasks whose successor or predecessor differs (HGS's count), plus the share
// served by another vehicle type, halved: 0 for the same routes, at most 1.

#include <cstddef>
#include <memory>
#include <set>
#include <vector>

#include "core/random.h"
#include "heuristics/memetic/cost_evaluator.h"
#include "heuristics/memetic/search_solution.h"

namespace rescueplan::heuristics::memetic {

struct Individual {
  explicit Individual(const SearchSolution& s);

  std::vector<std::vector<std::size_t>> routes;  // task nodes per vehicle
  std::vector<std::size_t> giant;                // the routes concatenated
  double makespan_s = 0.0, distance_m = 0.0, load_excess_kg = 0.0, range_excess_m = 0.0, latency_s = 0.0;
  bool feasible = true;
  std::vector<std::size_t> succ, pred, type;  // per task node; 0 is the base

  double cost(const CostEvaluator& ce) const {
    return ce.cost(makespan_s, distance_m, ce.penalty(load_excess_kg, range_excess_m), latency_s);
  }
};

double broken_pairs_distance(const Individual& a, const Individual& b);

struct PopulationParameters {
  int min_population = 25;
  int generation_size = 40;
  int elite = 4;
  int close = 5;
};

class Population {
 public:
  explicit Population(PopulationParameters p) : p_(p) {}

  // Into the feasible or infeasible subpopulation; survivors selection when it exceeds mu + lambda.
  void add(std::unique_ptr<Individual> individual, const CostEvaluator& ce);
  // Binary tournament on biased fitness over both subpopulations. Requires size() > 0.
  const Individual& select_parent(const CostEvaluator& ce, Rng& rng);
  std::size_t size() const { return feasible_.members.size() + infeasible_.members.size(); }
  void clear();

 private:
  struct Member {
    std::unique_ptr<Individual> individual;
    std::multiset<std::pair<double, const Individual*>> proximity;
    double biased_fitness = 0.0;
  };
  struct SubPopulation {
    std::vector<Member> members;
  };
  void update_biased_fitness(SubPopulation& sub, const CostEvaluator& ce) const;
  double average_closest(const Member& m) const;
  void remove_worst(SubPopulation& sub, const CostEvaluator& ce);

  PopulationParameters p_;
  SubPopulation feasible_, infeasible_;
};

}  // namespace rescueplan::heuristics::memetic
