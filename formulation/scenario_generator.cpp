#include "formulation/scenario_generator.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "formulation/constructive_check.h"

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
  return "";
}

Instance generate_scenario(const GeneratorOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) throw std::invalid_argument(why);
  Rng rng(options.seed);
  constexpr int attempts = 200;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    Instance instance(draw(options, rng));
    if (constructive_assignment(instance).feasible) return instance;
  }
  throw std::invalid_argument(fmt::format("no feasible scenario in {} draws: the fleet ({} UAVs, {} UGVs) cannot serve {} tasks",
                                       attempts, options.uavs, options.ugvs, options.tasks));
}

}  // namespace rescueplan
