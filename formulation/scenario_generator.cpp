#include "formulation/scenario_generator.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "formulation/constructive_check.h"
#include "formulation/obvious_infeasibility.h"
#include "formulation/travel_matrices.h"

namespace rescueplan {
namespace {

double round_to(double v, double step) { return std::round(v / step) * step; }

Point in_annulus(Rng& rng, double r_min, double r_max) {
  // Uniform by area: the radius is the square root of a uniform draw between the squared radii.
  const double r = std::sqrt(rng.uniform(r_min * r_min, r_max * r_max));
  const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
  return {round_to(r * std::cos(a), 0.1), round_to(r * std::sin(a), 0.1)};
}

bool clear_of(const std::vector<Obstacle>& obstacles, Point p, double inflation) {
  return std::all_of(obstacles.begin(), obstacles.end(),
                     [&](const Obstacle& o) { return geometry::distance(p, o.center) >= o.radius_m + inflation; });
}

Instance::Data draw(const GeneratorOptions& opt, Rng& rng) {
  Instance::Data d;
  d.name = opt.name.empty() ? fmt::format("generated-{}-s{}", opt.tasks, opt.seed) : opt.name;
  d.bounds = {{-opt.half_width_m, -opt.half_width_m}, {opt.half_width_m, opt.half_width_m}};
  d.base = {0.0, 0.0};
  d.safety_distance_m = opt.safety_distance_m;

  // Obstacles: diameter 0.5-1.5 km, clear of the base by 200 m beyond the safety distance; kinds drawn at
  // random, but with at least one of each when there are two or more.
  while (static_cast<int>(d.obstacles.size()) < opt.obstacles) {
    Obstacle o;
    o.radius_m = round_to(rng.uniform(250.0, 750.0), 1.0);
    o.center = in_annulus(rng, 0.0, opt.obstacle_max_radius_m);
    o.blocks = rng.bernoulli(0.5) ? Blocks::all : Blocks::ground;
    if (geometry::distance(o.center, d.base) < o.radius_m + opt.safety_distance_m + 200.0) continue;
    d.obstacles.push_back(o);
  }
  if (opt.obstacles >= 2) {
    const bool all_same = std::all_of(d.obstacles.begin(), d.obstacles.end(),
                                      [&](const Obstacle& o) { return o.blocks == d.obstacles[0].blocks; });
    if (all_same) d.obstacles.back().blocks = d.obstacles[0].blocks == Blocks::all ? Blocks::ground : Blocks::all;
  }

  // Tasks: in free space with a 10 m margin; light (a UAV can carry) or heavy (UGV only), at least one heavy.
  for (int k = 0; k < opt.tasks; ++k) {
    Point p;
    do p = in_annulus(rng, opt.task_min_radius_m, opt.task_max_radius_m);
    while (!clear_of(d.obstacles, p, opt.safety_distance_m + 10.0));
    const bool heavy = rng.bernoulli(opt.heavy_share) || (k == opt.tasks - 1 && opt.tasks >= 3 &&
                                                          std::none_of(d.tasks.begin(), d.tasks.end(), [](const Task& t) {
                                                            return t.demand_kg > 5.0;
                                                          }));
    const double demand = heavy ? round_to(rng.uniform(6.0, 20.0), 0.1) : round_to(rng.uniform(0.5, 4.5), 0.1);
    d.tasks.push_back({fmt::format("T{}", k + 1), p, demand, 0.0});
  }

  // The paper's fleet: UAVs 60 km/h, 15 km, 5 kg; UGVs 30 km/h, 25 km, 50 kg.
  d.vehicle_types.push_back({"uav", VehicleKind::air, opt.uavs, 60.0 / 3.6, 15000.0, 5.0, 1.0, 0.0});
  d.vehicle_types.push_back({"ugv", VehicleKind::ground, opt.ugvs, 30.0 / 3.6, 25000.0, 50.0, 1.0, opt.ugv_min_turn_radius_m});
  return d;
}

// Priorities, deadlines, sorties and turnarounds on a drawn scenario. A deadline is a multiple of the
// earliest arrival any type could make alone (formulation/obvious_infeasibility.h), rounded to 10 s.
// `earliest`: earliest_arrivals of the drawn scenario (its mission fields do not change them).
Instance::Data with_mission_fields(Instance::Data d, const GeneratorOptions& opt, Rng& rng,
                                   const std::vector<double>& earliest) {
  d.vehicle_types[0].sorties = opt.uav_sorties;
  d.vehicle_types[0].turnaround_s = opt.uav_turnaround_s;
  d.vehicle_types[1].sorties = opt.ugv_sorties;
  d.vehicle_types[1].turnaround_s = opt.ugv_turnaround_s;
  for (std::size_t k = 0; k < d.tasks.size(); ++k) {
    Task& t = d.tasks[k];
    const double u = rng.uniform();
    const bool critical = u < opt.critical_share;
    const bool serious = !critical && u < opt.critical_share + opt.serious_share;
    t.priority = critical ? 9.0 : serious ? 3.0 : 1.0;
    const bool due = critical || (serious && rng.bernoulli(0.5));
    const double factor = rng.uniform(opt.deadline_factor_min, opt.deadline_factor_max);
    if (due && std::isfinite(earliest[k])) t.deadline_s = std::max(10.0, std::ceil(factor * earliest[k] / 10.0) * 10.0);
  }
  return d;
}

// A witness that a mission scenario has a plan: tasks taken earliest deadline first, each appended to the
// open sortie of some vehicle or starting its next sortie, wherever it is reached soonest within payload and
// range per sortie, the sortie count and its deadline (appending never delays a task already placed).
bool greedy_sorties_serve_all(const Instance& instance, const TravelMatrices& travel) {
  std::vector<std::size_t> order(instance.num_tasks());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return instance.tasks()[a].deadline_s < instance.tasks()[b].deadline_s;
  });
  struct Open {
    int flown = 0;             // sorties started
    std::size_t at = 0;        // matrix index of the last stop (0: none yet)
    double clock = 0.0;        // when it leaves that stop
    double length = 0.0;       // of the open sortie so far
    double load = 0.0;
  };
  const auto& vehicles = instance.vehicles();
  std::vector<Open> open(vehicles.size());
  for (std::size_t t : order) {
    const Task& task = instance.tasks()[t];
    std::size_t chosen = vehicles.size();
    bool chosen_new = false;
    double chosen_arrival = 0.0;
    for (std::size_t v = 0; v < vehicles.size(); ++v) {
      const VehicleType& type = instance.vehicle_types()[vehicles[v].type];
      const DistanceMatrix& m = travel.of(type.kind);
      const Open& o = open[v];
      auto consider = [&](bool fresh, double start, std::size_t from, double length, double load) {
        const double arrival = start + m(from, t + 1) / type.speed_mps;
        if (!(load + task.demand_kg <= type.payload_kg) || !(length + m(from, t + 1) + m(t + 1, 0) <= type.range_m) ||
            !(arrival <= task.deadline_s))
          return;
        if (chosen == vehicles.size() || arrival < chosen_arrival) {
          chosen = v;
          chosen_new = fresh;
          chosen_arrival = arrival;
        }
      };
      if (o.flown > 0) consider(false, o.clock, o.at, o.length, o.load);
      if (o.flown < type.sorties) {
        const double back = o.flown == 0 ? 0.0 : o.clock + m(o.at, 0) / type.speed_mps + type.turnaround_s;
        consider(true, back, 0, 0.0, 0.0);
      }
    }
    if (chosen == vehicles.size()) return false;
    const VehicleType& type = instance.vehicle_types()[vehicles[chosen].type];
    const DistanceMatrix& m = travel.of(type.kind);
    Open& o = open[chosen];
    if (chosen_new) {
      ++o.flown;
      o.at = 0;
      o.length = o.load = 0.0;
    }
    o.length += m(o.at, t + 1);
    o.load += task.demand_kg;
    o.at = t + 1;
    o.clock = chosen_arrival + task.service_time_s;
  }
  return true;
}

}  // namespace

std::string GeneratorOptions::invalid_reason() const {
  if (tasks < 0) return "--tasks must be >= 0";
  if (uavs < 0 || ugvs < 0) return "--uavs and --ugvs must be >= 0";
  if (uavs + ugvs == 0) return "the fleet is empty: give --uavs or --ugvs";
  // draw() makes at least one task heavier than a UAV's 5 kg from three tasks on: only a UGV can carry it.
  if (ugvs == 0 && tasks >= 3) return "--ugvs must be >= 1: from 3 tasks on, a task is heavier than a UAV can carry";
  if (obstacles < 0) return "--obstacles must be >= 0";
  if (obstacles > 200) return "--obstacles must be at most 200";
  if (tasks > 5000) return "--tasks must be at most 5000";
  if (!(ugv_min_turn_radius_m >= 0.0)) return "--ugv-turn-radius must be >= 0";
  if (mission) {
    if (uav_sorties < 1 || ugv_sorties < 1 || uav_sorties > max_sorties || ugv_sorties > max_sorties)
      return fmt::format("sorties must be between 1 and {}", max_sorties);
    if (!(uav_turnaround_s >= 0.0) || !(ugv_turnaround_s >= 0.0)) return "turnarounds must be >= 0";
    if (!(critical_share >= 0.0 && serious_share >= 0.0 && critical_share + serious_share <= 1.0))
      return "the critical and serious shares must be >= 0 and sum to at most 1";
    if (!(deadline_factor_min >= 1.0 && deadline_factor_max >= deadline_factor_min))
      return "deadline factors must satisfy 1 <= min <= max";
  }
  return "";
}

Instance generate_scenario(const GeneratorOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument(why);
  Rng rng(options.seed);
  // Each draw builds the tasks' geodesic matrix, which grows as the square of the tasks: 200 draws of a
  // fleet too small for 1,000 tasks among 40 obstacles ran for over 11 minutes before the refusal. The
  // draws shrink with size (200 up to 100 tasks, 20 from 1,000), so a hopeless request fails in bounded time.
  const int attempts = std::clamp(20000 / std::max(options.tasks, 1), 20, 200);
  for (int attempt = 0; attempt < attempts; ++attempt) {
    if (options.mission) {
      // The geometry once per draw: the mission fields change no distance.
      Instance::Data drawn = draw(options, rng);
      const Instance plain(drawn);
      const TravelMatrices travel = travel_matrices(plain, DistanceModel::geodesic);
      const Instance instance(with_mission_fields(std::move(drawn), options, rng, earliest_arrivals(plain, travel)));
      if (greedy_sorties_serve_all(instance, travel)) return instance;
      continue;
    }
    Instance instance(draw(options, rng));
    if (constructive_assignment(instance).feasible) return instance;
  }
  throw std::invalid_argument(fmt::format("no feasible scenario in {} draws: the fleet ({} UAVs, {} UGVs) cannot serve {} tasks",
                                       attempts, options.uavs, options.ugvs, options.tasks));
}

}  // namespace rescueplan
