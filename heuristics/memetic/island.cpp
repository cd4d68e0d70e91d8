#include "heuristics/memetic/island.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "heuristics/memetic/crossover.h"
#include "heuristics/memetic/nearest_neighbour_tour.h"
#include "heuristics/memetic/split.h"

namespace rescueplan::heuristics::memetic {

PenaltyManager::PenaltyManager(const SearchData& data, const MemeticOptions& o) : target_(o.target_feasible) {
  // Cost units per metre: 1 for distance, the slowest vehicle's seconds per metre for makespan; a kg over
  // payload initially costs a round trip to the farthest task per heaviest demand (HGS: maxDist/maxDemand).
  // Latency: a metre of delay costs the slowest vehicle's seconds per metre for the most urgent task.
  unit_ = o.objective == Objective::distance ? 1.0 : 1.0 / data.min_speed();
  if (o.objective == Objective::latency) unit_ *= std::max(data.max_priority(), 1.0);
  range_weight_ = unit_;
  const double demand = data.max_demand() > 0.0 ? data.max_demand() : 1.0;
  load_weight_ = std::clamp(2.0 * unit_ * data.max_distance() / demand, 0.1 * unit_, 1e5 * unit_);
}

void PenaltyManager::record(const Outcome& o) {
  load_ok_ += o.load_ok;
  range_ok_ += o.range_ok;
  ++count_;
}

void PenaltyManager::update() {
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

Island::Island(const SearchData& data, const MemeticOptions& options, Rng& rng, Clock::time_point start,
               std::size_t threads)
    : data_(data),
      options_(options),
      rng_(rng),
      start_(start),
      penalties_(data, options),
      ls_options_{options.held_karp_max_tasks, options.swap_star},
      exact_(options.objective, options.tie_weight, 0.0, 0.0),
      population_({options.min_population, options.generation_size, options.elite, options.close}),
      clock_(Termination::after_seconds(options.time_limit_s, start)),
      tour_(data.num_tasks()) {
  std::iota(tour_.begin(), tour_.end(), std::size_t{1});
  if (data.num_types() == 1 && data.type_profile(0).payload_kg > 0.0) {
    double demand = 0.0;
    for (std::size_t t = 1; t <= data.num_tasks(); ++t) demand += data.demand(t);
    bin_packing_routes_ = static_cast<std::size_t>(std::ceil(demand / data.type_profile(0).payload_kg - 1e-9));
  }
  threads = std::clamp<std::size_t>(threads, 1, static_cast<std::size_t>(options.offspring_batch));
  if (options.offspring_batch > 1 && threads > 1) {
    if (data.mission())
      for (std::size_t t = 1; t < threads; ++t) thread_data_.push_back(data);
    runner_.emplace(threads);
  }
}

bool Island::stop() {
  if (!stop_reason_.empty()) return true;
  if (auto why = termination_.reason({iterations_, since_best_})) stop_reason_ = *why;
  return !stop_reason_.empty();
}

void Island::admit(std::unique_ptr<Individual> ind, const CostEvaluator& ce, bool migrant) {
  // An educated individual counts from -1: the offspring counters were raised before its search.
  const std::int64_t improved = migrant ? 0 : -1;
  if (ind->feasible) {
    const double c = ind->cost(exact_);
    if (!restart_best_ || c < *restart_best_ - 1e-9) {
      restart_best_ = c;
      since_restart_best_ = improved;
    }
    if (!best_ || c < best_->cost(exact_) - 1e-9) {
      best_ = *ind;
      since_best_ = improved;
      if (!migrant) improvements_.push_back({elapsed(), iterations_, ind->makespan_s, ind->distance_m, ind->latency_s});
    }
  } else {
    const double c = ind->cost(ce);
    if (!best_infeasible_ || c < best_infeasible_cost_) {
      best_infeasible_ = *ind;
      best_infeasible_cost_ = c;
    }
  }
  population_.add(std::move(ind), ce);
}

template <class OnSearched>
std::vector<SearchSolution> Island::educate(const std::vector<std::size_t>& tour, std::span<const std::size_t> caps,
                                            const SearchData& data, Rng& rng, const PenaltyManager& penalties,
                                            OnSearched on_searched) {
  std::vector<SearchSolution> outcomes;
  const CostEvaluator ce = penalties.evaluator(options_.objective, options_.tie_weight);
  auto routes = split_giant_tour(data, ce, tour, default_exact_split_labels, caps);
  if (!routes) return outcomes;
  SearchSolution s(data, *routes);
  local_search(s, ce, ls_options_, rng, clock_);
  on_searched(s);
  outcomes.push_back(s);
  if (!s.feasible() && rng.bernoulli(options_.repair_probability)) {
    SearchSolution repaired = s;
    for (double factor : {10.0, 100.0}) {
      local_search(repaired, penalties.evaluator(options_.objective, options_.tie_weight, factor), ls_options_, rng, clock_);
      if (repaired.feasible() || clock_({})) break;
    }
    if (repaired.feasible()) outcomes.push_back(std::move(repaired));
  }
  return outcomes;
}

// Serial: the outcome is recorded, and the weights may be updated, before the repair is priced.
void Island::educate_now(const std::vector<std::size_t>& tour, std::span<const std::size_t> caps) {
  const CostEvaluator ce = penalties_.evaluator(options_.objective, options_.tie_weight);
  std::vector<SearchSolution> outcomes = educate(tour, caps, data_, rng_, penalties_, [&](const SearchSolution& s) {
    penalties_.record(PenaltyManager::Outcome::of(s));
    if (++educated_ % options_.penalty_update_interval == 0) penalties_.update();
  });
  for (const SearchSolution& o : outcomes) admit(std::make_unique<Individual>(o), ce, false);
}

// A batch: every draw from rng_ first, in a fixed order (parents, crossover, the offspring's own generator
// seed, then a random tour of the initial population while some are left, and its seed), then the
// educations apart, each on its own generator and the weights as the batch began, then the records and
// admissions in the order drawn. Nothing a thread does reaches another job, so the outcome does not depend on
// the number of threads or on which runs which job.
void Island::evolve_batch() {
  const PenaltyManager weights = penalties_;
  const CostEvaluator ce = weights.evaluator(options_.objective, options_.tie_weight);
  const std::size_t batch = static_cast<std::size_t>(options_.offspring_batch);
  std::size_t used = 0;
  auto next_job = [&]() -> Job& { return job(used++); };
  for (std::size_t k = 0; k < batch && (k == 0 || !stop()); ++k) {
    const Individual& p1 = population_.select_parent(ce, rng_);
    const Individual& p2 = population_.select_parent(ce, rng_);
    Job& child = next_job();
    child.tour = order_crossover(p1.giant, p2.giant, rng_);
    child.caps = route_caps(p1);
    child.seed = rng_.next();
    child.random = false;
    count_offspring();
    if (random_left_ > 0) {
      rng_.shuffle(tour_);
      Job& random = next_job();
      random.tour = tour_;
      random.caps.clear();
      random.seed = rng_.next();
      random.random = true;
      --random_left_;
    }
  }
  educate_jobs(used, weights);
}

// The jobs [0, used) educated apart, up to one per thread, then recorded and admitted in their order.
void Island::educate_jobs(std::size_t used, const PenaltyManager& weights) {
  auto run = [&](std::size_t j, std::size_t thread) {
    Job& job = jobs_[j];
    Rng rng(job.seed);
    const SearchData& data = thread == 0 || thread_data_.empty() ? data_ : thread_data_[thread - 1];
    job.outcomes = educate(job.tour, job.caps, data, rng, weights,
                           [&](const SearchSolution& s) { job.searched = PenaltyManager::Outcome::of(s); });
  };
  if (runner_) {
    // Which thread runs which job, and when, changes nothing, so the searches from random tours start
    // first: from a random tour a search takes about twice as long as from an offspring (1,000 tasks), and a
    // thread that ends early then takes a short job instead of waiting at the batch's end for a long one.
    std::vector<std::size_t> order(used);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_partition(order.begin(), order.end(), [&](std::size_t j) { return jobs_[j].random; });
    runner_->run(used, [&](std::size_t k, std::size_t thread) { run(order[k], thread); });
  } else
    for (std::size_t j = 0; j < used; ++j) run(j, 0);
  const CostEvaluator ce = weights.evaluator(options_.objective, options_.tie_weight);
  for (std::size_t j = 0; j < used; ++j) {
    Job& job = jobs_[j];
    if (job.outcomes.empty()) continue;  // no split
    penalties_.record(job.searched);
    if (++educated_ % options_.penalty_update_interval == 0) penalties_.update();
    for (const SearchSolution& o : job.outcomes) admit(std::make_unique<Individual>(o), ce, false);
    job.outcomes.clear();
  }
}

Island::Job& Island::job(std::size_t k) {
  if (jobs_.size() <= k) jobs_.resize(k + 1);
  return jobs_[k];
}

// HGS-CVRP splits an offspring into at most as many routes as its first parent has, or the bin-packing
// bound ceil(demand / capacity) when that is more: a split on the whole fleet may open routes that the local
// search then has to empty one task at a time. For the total-distance objective on one vehicle type (HGS's
// setting); elsewhere the fleet's counts alone (a mixed fleet's types, a makespan that wants more routes).
std::vector<std::size_t> Island::route_caps(const Individual& parent) const {
  if (data_.mission() || options_.objective != Objective::distance || data_.num_types() != 1) return {};
  std::size_t routes = 0;
  for (const auto& r : parent.routes) routes += !r.empty();
  return {std::max(routes, bin_packing_routes_)};
}

void Island::count_offspring() {
  if (++iterations_ == 1) first_offspring_s_ = elapsed();
  ++since_best_;
  ++since_restart_best_;
}

void Island::receive(const Individual& migrant) {
  admit(std::make_unique<Individual>(migrant), penalties_.evaluator(options_.objective, options_.tie_weight), true);
}

void Island::educate_random() {
  rng_.shuffle(tour_);
  educate_now(tour_, {});
  --random_left_;
}

// The initial giant tours of a (re)start: initial_batch nearest-neighbour tours before the first offspring,
// then random ones, one after each offspring, so that at 1,000 tasks (half a second per search from a
// random tour, a third of that from a nearest-neighbour one) the crossover starts within a second instead
// of after the whole initial population. With batches of offspring the nearest-neighbour tours are one
// batch too: all drawn first (each from its random task), then educated apart.
void Island::initialise(bool first_regardless) {
  random_left_ = options_.initial_individuals;
  const int batch = std::min(options_.initial_individuals, options_.initial_batch);
  if (options_.offspring_batch > 1) {
    if (first_regardless || !stop()) {
      for (int k = 0; k < batch; ++k) {
        Job& j = job(static_cast<std::size_t>(k));
        j.tour = nearest_neighbour_tour(data_, rng_);
        j.caps.clear();
        j.seed = rng_.next();
        j.random = false;
        --random_left_;
      }
      const PenaltyManager weights = penalties_;
      educate_jobs(static_cast<std::size_t>(batch), weights);
    }
  } else {
    for (int k = 0; k < batch && ((first_regardless && k == 0) || !stop()); ++k) {
      educate_now(nearest_neighbour_tour(data_, rng_), {});
      --random_left_;
    }
  }
  while (population_.size() == 0 && random_left_ > 0 && !stop()) educate_random();  // no split yet
}

std::string Island::evolve(const Termination& termination) {
  termination_ = termination;
  stop_reason_.clear();
  for (;;) {
    // Until a first individual exists the clock does not stop the search, so that a plan comes out of any
    // limit, however short (a remaining problem solved again late in a replan gets milliseconds).
    const bool nothing_yet = !best_ && !best_infeasible_;
    if (stop() && !nothing_yet) break;
    if (!initialised_) {
      initialised_ = true;
      initialise(nothing_yet);
    }
    if (population_.size() == 0 || stop()) break;
    if (options_.offspring_batch > 1) {
      evolve_batch();
    } else {
      const CostEvaluator ce = penalties_.evaluator(options_.objective, options_.tie_weight);
      const Individual& p1 = population_.select_parent(ce, rng_);
      const Individual& p2 = population_.select_parent(ce, rng_);
      const std::vector<std::size_t> child = order_crossover(p1.giant, p2.giant, rng_);
      count_offspring();
      educate_now(child, route_caps(p1));
      if (random_left_ > 0 && !stop()) educate_random();
    }
    if (options_.restart_after > 0 && since_restart_best_ >= options_.restart_after) {
      population_.clear();
      restart_best_.reset();
      since_restart_best_ = 0;
      ++restarts_;
      initialised_ = false;
    }
  }
  return stop_reason_.empty() ? "no_split" : stop_reason_;
}

}  // namespace rescueplan::heuristics::memetic
