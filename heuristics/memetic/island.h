#pragma once
// One population of the memetic solver and the search that evolves it: random giant tours decoded by the
// split and educated by the local search under adaptive penalties, then offspring by order crossover, with
// restarts. run_memetic (memetic.h) runs one island, or several in parallel that exchange their best
// solution at fixed offspring counts (docs/heuristics.md, "Memetic", "Islands").

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/random.h"
#include "formulation/termination.h"
#include "heuristics/memetic/batch_runner.h"
#include "heuristics/memetic/local_search.h"
#include "heuristics/memetic/memetic_options.h"
#include "heuristics/memetic/population.h"
#include "heuristics/memetic/search_data.h"

namespace rescueplan::heuristics::memetic {

// One improvement of an island's best feasible solution, with the island's own offspring count.
struct IslandImprovement {
  double time_s = 0.0;
  std::int64_t iteration = 0;
  double makespan_s = 0.0, distance_m = 0.0, latency_s = 0.0;
};

// Adapts the penalty weights towards a target share of feasible local-search outcomes (HGS-CVRP).
class PenaltyManager {
 public:
  PenaltyManager(const SearchData& data, const MemeticOptions& o);
  CostEvaluator evaluator(Objective objective, double tie_weight, double factor = 1.0) const {
    return CostEvaluator(objective, tie_weight, factor * load_weight_, factor * range_weight_);
  }
  // What the adaptation counts of one local-search outcome: whether it keeps payload, and range.
  struct Outcome {
    bool load_ok = false, range_ok = false;
    static Outcome of(const SearchSolution& s) { return {s.load_excess() <= 0.0, s.range_excess() <= 0.0}; }
  };
  void record(const Outcome& o);
  void update();

 private:
  double target_, unit_ = 1.0, load_weight_ = 1.0, range_weight_ = 1.0;
  int load_ok_ = 0, range_ok_ = 0, count_ = 0;
};

class Island {
 public:
  using Clock = std::chrono::steady_clock;

  // `data` and `rng` are the island's own (neither is shared with another island); `start` is when the run
  // began, for the improvement times and the clock that bounds each local search. `threads` educate each
  // batch of offspring (MemeticOptions::offspring_batch); they change the time, not the plan.
  Island(const SearchData& data, const MemeticOptions& options, Rng& rng, Clock::time_point start,
         std::size_t threads = 1);

  // Generates offspring (after the initial population, on the first call) until `termination` holds for
  // {offspring, offspring since the best feasible improved}; returns its reason, or "no_split" when no
  // giant tour could be split onto the fleet.
  std::string evolve(const Termination& termination);

  // A copy of another island's solution, added to the population as if educated here (no local search).
  void receive(const Individual& migrant);

  const std::optional<Individual>& best() const { return best_; }
  double best_cost() const { return best_->cost(exact_); }
  const std::optional<Individual>& best_infeasible() const { return best_infeasible_; }
  double best_infeasible_cost() const { return best_infeasible_cost_; }
  std::int64_t iterations() const { return iterations_; }
  double first_offspring_s() const { return first_offspring_s_; }
  int restarts() const { return restarts_; }
  const std::vector<IslandImprovement>& improvements() const { return improvements_; }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // The local search of one giant tour, and with probability repair_probability the repair of an infeasible
  // outcome, priced by `penalties`; on_searched(outcome) runs between the two. The outcomes, the searched one
  // first; none when the tour cannot be split.
  template <class OnSearched>
  std::vector<SearchSolution> educate(const std::vector<std::size_t>& tour, std::span<const std::size_t> caps,
                                      const SearchData& data, Rng& rng, const PenaltyManager& penalties,
                                      OnSearched on_searched);
  // Serial: records and admits as it goes. `caps`: the split's routes per type (route_caps), or none.
  void educate_now(const std::vector<std::size_t>& tour, std::span<const std::size_t> caps);
  std::vector<std::size_t> route_caps(const Individual& parent) const;  // for an offspring of `parent` first
  void admit(std::unique_ptr<Individual> individual, const CostEvaluator& ce, bool migrant);
  void educate_random();
  void count_offspring();
  void evolve_batch();  // offspring_batch > 1: draws, educates apart, admits in order
  void educate_jobs(std::size_t used, const PenaltyManager& weights);
  void initialise(bool first_regardless);  // true: the first tour is educated whatever the clock says
  bool stop();

  const SearchData& data_;
  const MemeticOptions& options_;
  Rng& rng_;
  Clock::time_point start_;
  PenaltyManager penalties_;
  LocalSearchOptions ls_options_;
  CostEvaluator exact_;  // compares feasible solutions
  Population population_;
  Termination clock_;        // bounds every local search (offspring counts cannot change inside one)
  Termination termination_;  // of the current evolve()
  std::string stop_reason_;

  std::optional<Individual> best_, best_infeasible_;
  double best_infeasible_cost_ = 0.0;
  std::int64_t iterations_ = 0, since_best_ = 0, since_restart_best_ = 0, educated_ = 0;
  std::optional<double> restart_best_;
  double first_offspring_s_ = -1.0;
  int restarts_ = 0;
  bool initialised_ = false;
  std::vector<IslandImprovement> improvements_;
  std::vector<std::size_t> tour_;
  int random_left_ = 0;
  std::size_t bin_packing_routes_ = 0;  // ceil(total demand / payload) on one vehicle type

  // Batches: a job per giant tour; per thread its own copy of the data under the mission model (the route
  // scorer and its cache are state; in the paper model the data is read only and shared).
  struct Job {
    std::vector<std::size_t> tour;
    std::vector<std::size_t> caps;  // route_caps of its first parent; empty for a random or nearest-neighbour tour
    std::uint64_t seed = 0;
    bool random = false;  // a random tour: its search is the longest of a batch (educate_jobs)
    std::vector<SearchSolution> outcomes;
    PenaltyManager::Outcome searched;  // of the local search, before any repair
  };
  Job& job(std::size_t k);  // jobs_[k], made when missing
  std::vector<Job> jobs_;
  std::vector<SearchData> thread_data_;  // threads 1.. (thread 0 reads data_)
  std::optional<BatchRunner> runner_;
};

}  // namespace rescueplan::heuristics::memetic
