#include "heuristics/memetic/search_data.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <numeric>
#include <tuple>

namespace rescueplan::heuristics::memetic {

SearchData::SearchData(const Instance& instance, const TravelMatrices& travel, int neighbours,
                       std::optional<Objective> mission, std::span<const std::size_t> tie_rank)
    : instance_(&instance), mission_(mission) {
  const std::size_t n = instance.num_tasks();
  demand_.assign(n + 1, 0.0);
  service_.assign(n + 1, 0.0);
  for (std::size_t t = 0; t < n; ++t) {
    demand_[t + 1] = instance.tasks()[t].demand_kg;
    service_[t + 1] = instance.tasks()[t].service_time_s;
    max_demand_ = std::max(max_demand_, demand_[t + 1]);
    max_priority_ = t == 0 ? instance.tasks()[t].priority : std::max(max_priority_, instance.tasks()[t].priority);
  }
  const auto is_symmetric = [](const DistanceMatrix& m) {
    for (std::size_t i = 0; i < m.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (std::bit_cast<std::uint64_t>(m(i, j)) != std::bit_cast<std::uint64_t>(m(j, i))) return false;
    return true;
  };
  const bool air_symmetric = is_symmetric(travel.air);
  const bool ground_symmetric = &travel.ground == &travel.air ? air_symmetric : is_symmetric(travel.ground);
  const auto& types = instance.vehicle_types();
  min_speed_ = types.empty() ? 1.0 : types.front().speed_mps;
  for (std::size_t k = 0; k < types.size(); ++k) {
    VehicleProfile p{&travel.of(types[k].kind), k, types[k].speed_mps, types[k].range_m, types[k].payload_kg};
    p.symmetric = p.matrix == &travel.air ? air_symmetric : ground_symmetric;
    type_profiles_.push_back(p);
    type_counts_.push_back(types[k].count);
    min_speed_ = std::min(min_speed_, types[k].speed_mps);
  }
  vehicles_of_type_.resize(types.size());
  for (std::size_t v = 0; v < instance.vehicles().size(); ++v) {
    const std::size_t k = instance.vehicles()[v].type;
    vehicles_.push_back(type_profiles_[k]);
    vehicles_of_type_[k].push_back(v);
  }
  for (std::size_t i = 1; i <= n; ++i)
    for (const DistanceMatrix* m : {&travel.air, &travel.ground})
      if (m->reachable(0, i)) max_distance_ = std::max(max_distance_, (*m)(0, i));

  angle_.assign(n + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    const geometry::Point d = instance.location(i) - instance.base();
    if (d.x == 0.0 && d.y == 0.0) continue;
    const double turns = std::atan2(d.y, d.x) / (2.0 * std::numbers::pi);  // in [-1/2, 1/2]
    angle_[i] = static_cast<int>(std::lround(turns * 65536.0)) & 0xffff;
  }

  auto closeness = [&](std::size_t i, std::size_t j) {
    return std::min(travel.air(i, j) + travel.air(j, i), travel.ground(i, j) + travel.ground(j, i));
  };
  neighbours_.assign(n + 1, {});
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(std::max(neighbours, 0)), n > 0 ? n - 1 : 0);
  // The k nearest by (closeness, index): each closeness computed once and only the k kept sorted, which made
  // this a third of a second at 1,000 tasks with a full sort that recomputed both per comparison.
  std::vector<std::tuple<double, std::size_t, std::size_t>> others;  // closeness, tie rank, node
  for (std::size_t i = 1; i <= n; ++i) {
    others.clear();
    for (std::size_t j = 1; j <= n; ++j)
      if (j != i) others.emplace_back(closeness(i, j), tie_rank.empty() ? j : tie_rank[j], j);
    std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(k), others.end());
    neighbours_[i].reserve(k);
    for (std::size_t q = 0; q < k; ++q) neighbours_[i].push_back(std::get<2>(others[q]));
  }

  if (mission_) {
    std::vector<const DistanceMatrix*> matrices;
    for (const VehicleProfile& p : type_profiles_) matrices.push_back(p.matrix);
    mission_scorer_.emplace(instance, std::move(matrices), *mission_, 2.0 * max_distance_);
    mission_cache_.emplace();
  }
}

SearchData::MissionLookup SearchData::prefetch_mission_score(std::size_t type, std::span<const std::size_t> nodes) const {
  if (!MissionScoreCache::keeps(nodes)) return {};
  const MissionLookup lookup{true, MissionScoreCache::hash(type, nodes)};
  mission_cache_->prefetch(lookup.hash);
  return lookup;
}

MissionRouteScore SearchData::mission_score(std::size_t type, std::span<const std::size_t> nodes) const {
  return mission_score(type, nodes, MissionLookup{MissionScoreCache::keeps(nodes), MissionScoreCache::hash(type, nodes)});
}

MissionRouteScore SearchData::mission_score(std::size_t type, std::span<const std::size_t> nodes, MissionLookup lookup) const {
  if (!lookup.kept) return mission_scorer_->score(type, nodes);
  if (const MissionRouteScore* kept = mission_cache_->find(type, nodes, lookup.hash)) return *kept;
  const MissionRouteScore score = mission_scorer_->score(type, nodes);
  mission_cache_->insert(type, nodes, lookup.hash, score);
  return score;
}

}  // namespace rescueplan::heuristics::memetic
