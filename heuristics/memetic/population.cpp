#include "heuristics/memetic/population.h"

#include <algorithm>
#include <numeric>

namespace rescueplan::heuristics::memetic {

Individual::Individual(const SearchSolution& s)
    : makespan_s(s.makespan()), distance_m(s.total_distance()), load_excess_kg(s.load_excess()),
      range_excess_m(s.range_excess()), latency_s(s.latency()), feasible(s.feasible()) {
  const std::size_t n = s.data().num_tasks();
  succ.assign(n + 1, 0);
  pred.assign(n + 1, 0);
  type.assign(n + 1, 0);
  routes.resize(s.num_routes());
  for (std::size_t r = 0; r < s.num_routes(); ++r) {
    const SearchRoute& route = s.route(r);
    routes[r] = s.tasks_of(r);
    for (std::size_t k = 1; k + 1 < route.nodes.size(); ++k) {
      const std::size_t node = route.nodes[k];
      pred[node] = route.nodes[k - 1];
      succ[node] = route.nodes[k + 1];
      type[node] = route.profile->type;
    }
  }
  giant = s.giant_tour();
}

double broken_pairs_distance(const Individual& a, const Individual& b) {
  const std::size_t n = a.succ.size() - 1;
  if (n == 0) return 0.0;
  std::size_t broken = 0, retyped = 0;
  for (std::size_t j = 1; j <= n; ++j) {
    if (a.succ[j] != b.succ[j] && a.succ[j] != b.pred[j]) ++broken;
    if (a.pred[j] == 0 && b.pred[j] != 0 && b.succ[j] != 0) ++broken;
    if (a.type[j] != b.type[j]) ++retyped;
  }
  return 0.5 * (static_cast<double>(broken) + static_cast<double>(retyped)) / static_cast<double>(n);
}

void Population::add(std::unique_ptr<Individual> individual, const CostEvaluator& ce) {
  SubPopulation& sub = individual->feasible ? feasible_ : infeasible_;
  Member m;
  m.individual = std::move(individual);
  for (Member& other : sub.members) {
    const double d = broken_pairs_distance(*m.individual, *other.individual);
    other.proximity.insert({d, m.individual.get()});
    m.proximity.insert({d, other.individual.get()});
  }
  sub.members.push_back(std::move(m));
  if (sub.members.size() > static_cast<std::size_t>(p_.min_population + p_.generation_size))
    while (sub.members.size() > static_cast<std::size_t>(p_.min_population)) remove_worst(sub, ce);
}

double Population::average_closest(const Member& m) const {
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(p_.close), m.proximity.size());
  if (k == 0) return 0.0;
  double total = 0.0;
  auto it = m.proximity.begin();
  for (std::size_t i = 0; i < k; ++i, ++it) total += it->first;
  return total / static_cast<double>(k);
}

void Population::update_biased_fitness(SubPopulation& sub, const CostEvaluator& ce) const {
  const std::size_t size = sub.members.size();
  if (size == 0) return;
  if (size == 1) {
    sub.members[0].biased_fitness = 0.0;
    return;
  }
  std::vector<std::size_t> by_cost(size);
  std::iota(by_cost.begin(), by_cost.end(), std::size_t{0});
  std::vector<double> cost(size), diversity(size);
  for (std::size_t i = 0; i < size; ++i) {
    cost[i] = sub.members[i].individual->cost(ce);
    diversity[i] = average_closest(sub.members[i]);
  }
  std::stable_sort(by_cost.begin(), by_cost.end(), [&](std::size_t a, std::size_t b) { return cost[a] < cost[b]; });
  std::vector<std::size_t> by_diversity(by_cost);  // most diverse first; ties by cost rank
  std::stable_sort(by_diversity.begin(), by_diversity.end(),
                   [&](std::size_t a, std::size_t b) { return diversity[a] > diversity[b]; });
  std::vector<double> fit_rank(size), div_rank(size);
  const double denom = static_cast<double>(size - 1);
  for (std::size_t r = 0; r < size; ++r) {
    fit_rank[by_cost[r]] = static_cast<double>(r) / denom;
    div_rank[by_diversity[r]] = static_cast<double>(r) / denom;
  }
  const double diversity_weight = 1.0 - static_cast<double>(p_.elite) / static_cast<double>(size);
  for (std::size_t i = 0; i < size; ++i)
    sub.members[i].biased_fitness = fit_rank[i] + (size <= static_cast<std::size_t>(p_.elite) ? 0.0 : diversity_weight * div_rank[i]);
}

void Population::remove_worst(SubPopulation& sub, const CostEvaluator& ce) {
  update_biased_fitness(sub, ce);
  std::size_t worst = 0;
  bool worst_clone = false;
  for (std::size_t i = 0; i < sub.members.size(); ++i) {
    const auto& prox = sub.members[i].proximity;
    const bool clone = !prox.empty() && prox.begin()->first < 1e-12;
    const double f = sub.members[i].biased_fitness;
    const bool worse = i == 0 || (clone && !worst_clone) ||
                       (clone == worst_clone && f > sub.members[worst].biased_fitness);
    if (worse) {
      worst = i;
      worst_clone = clone;
    }
  }
  const Individual* gone = sub.members[worst].individual.get();
  sub.members.erase(sub.members.begin() + static_cast<std::ptrdiff_t>(worst));
  for (Member& m : sub.members)
    for (auto it = m.proximity.begin(); it != m.proximity.end(); ++it)
      if (it->second == gone) {
        m.proximity.erase(it);
        break;
      }
}

const Individual& Population::select_parent(const CostEvaluator& ce, Rng& rng) {
  update_biased_fitness(feasible_, ce);
  update_biased_fitness(infeasible_, ce);
  const std::size_t nf = feasible_.members.size(), total = size();
  auto pick = [&]() -> const Member& {
    const std::size_t k = rng.below(std::uint64_t{total});
    return k < nf ? feasible_.members[k] : infeasible_.members[k - nf];
  };
  const Member& a = pick();
  const Member& b = pick();
  return *(b.biased_fitness < a.biased_fitness ? b : a).individual;
}

void Population::clear() {
  feasible_.members.clear();
  infeasible_.members.clear();
}

}  // namespace rescueplan::heuristics::memetic
