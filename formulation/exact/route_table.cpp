#include "formulation/exact/route_table.h"

#include "formulation/route_cost.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace rescueplan::exact {

RouteTable::RouteTable(const Instance& instance, const TravelMatrices& travel) : n_(instance.num_tasks()) {
  const std::size_t full = std::size_t{1} << n_;
  std::vector<double> load(full, 0.0), service(full, 0.0);
  for (std::size_t s = 1; s < full; ++s) {
    const std::size_t t = static_cast<std::size_t>(std::countr_zero(s));
    const std::size_t rest = s & (s - 1);
    load[s] = load[rest] + instance.tasks()[t].demand_kg;
    service[s] = service[rest] + instance.tasks()[t].service_time_s;
  }
  const DistanceMatrix* built[2] = {nullptr, nullptr};
  for (std::size_t ti = 0; ti < instance.vehicle_types().size(); ++ti) {
    const VehicleType& type = instance.vehicle_types()[ti];
    if (type.count <= 0) continue;
    const DistanceMatrix& m = travel.of(type.kind);
    std::size_t tour = tours_.size();
    for (std::size_t b = 0; b < tours_.size(); ++b)
      if (*built[b] == m) tour = b;
    if (tour == tours_.size()) {
      built[tour] = &m;
      tours_.emplace_back(m, n_);
      // The optimal order's length summed as route_length() sums it, so that the evaluator's range check
      // and distances agree with the DP's to the last bit.
      std::vector<double> lengths(full, 0.0);
      for (std::size_t s = 1; s < full; ++s) {
        const double hk = tours_.back().length(static_cast<TaskMask>(s));
        lengths[s] = std::isfinite(hk) ? route_length(m, tours_.back().order(static_cast<TaskMask>(s))) : hk;
      }
      lengths_.push_back(std::move(lengths));
    }
    TypeRoutes routes;
    routes.type = ti;
    routes.max_routes = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(type.count), n_));
    routes.length_m.assign(full, DistanceMatrix::unreachable);
    routes.duration_s.assign(full, DistanceMatrix::unreachable);
    routes.length_m[0] = 0.0;
    routes.duration_s[0] = 0.0;
    for (std::size_t s = 1; s < full; ++s) {
      const double length = lengths_[tour][s];
      if (!std::isfinite(length) || length > type.range_m || load[s] > type.payload_kg) continue;
      routes.length_m[s] = length;
      routes.duration_s[s] = length / type.speed_mps + service[s];
      servable_ |= static_cast<TaskMask>(s);
    }
    tour_of_.push_back(tour);
    types_.push_back(std::move(routes));
  }
}

}  // namespace rescueplan::exact
