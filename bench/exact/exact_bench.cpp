// exact_bench: the exact side's protocol (docs/BENCHMARKS.md, "Exact side"). Deterministic: fixed seeds,
// generated obstacle-free scenarios with Euclidean matrices, and the CVRPLIB files. Usage:
//   exact_bench [MILP_SECONDS=60]
//   exact_bench bounds     the lower bounds only: generated 8-15 tasks against the DP optimum (no MILP), then
//                          paper-15/30/60 (geodesic matrices) with every bound named
//   exact_bench cg [SECONDS=60] [NG=8]  the column-generation bound: its root value against the published optimum
//                          of each CVRPLIB A/E/P file (the file's fleet, rounded distances), then on
//                          paper-30/60 (geodesic) against the other bounds, distance and makespan
//   exact_bench bnp [SECONDS=60] [CUTS=1] [FILE...]  branch-and-price on the same CVRPLIB files (or the named
//                          ones, paper-30 and paper-60 among them), proven optimal or the bound at the limit, against the published optimum;
//                          then paper-30/60 distance; BNP_ROOT_CUT_ROUNDS, BNP_NODE_CUT_ROUNDS and
//                          BNP_CUTS_PER_ROUND override the cut settings for experiments, BNP_SUBSET_ROWS the
//                          most subset-row cuts (0: none), BNP_NG the ng-neighbourhoods' size (8),
//                          BNP_ENUMERATION=0 turns route enumeration off,
//                          BNP_START=none starts without the memetic's plan (which `solve --allocation bnp`
//                          starts from, heuristics::memetic::start_plan_options)
//   exact_bench mission    the mission model: 12 tasks, 3 UAV + 2 UGV with 3 sorties each, priorities and
//                          deadlines (mission_like below), proven optimal for each objective, with every bound

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "formulation/benchmark_io.h"
#include "formulation/exact/branch_and_price.h"
#include "formulation/exact/column_generation.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/lower_bounds.h"
#include "formulation/exact/milp.h"
#include "formulation/load_instance.h"
#include "core/random.h"
#include "formulation/scenario_generator.h"
#include "heuristics/memetic/memetic.h"

using namespace rescueplan;
using namespace rescueplan::exact;

namespace {

double value_of(const SolveResult& r, Objective o) { return objective_value(r.cost, o); }

Instance paper_like(int tasks, std::uint64_t seed) {
  GeneratorOptions g;
  g.tasks = tasks;
  g.uavs = 10;
  g.ugvs = 5;
  g.obstacles = 0;
  g.seed = seed;
  return generate_scenario(g);
}

void run(const Instance& instance, const TravelMatrices& travel, Objective o, double milp_seconds, bool with_milp) {
  const SolveResult dp = solve_exact_dp(instance, travel, {o});
  fmt::print("{:<22} {:<8} exact-dp  {:<10} makespan {:10.2f} s  distance {:10.2f} m  time {:7.3f} s\n",
             instance.name(), to_string(o), to_string(dp.status), dp.cost.makespan_s, dp.cost.total_distance_m,
             dp.runtime_s);
  const double optimum = value_of(dp, o);
  const auto start = std::chrono::steady_clock::now();
  LowerBoundOptions lb{o};
  lb.upper_bound = optimum;
  const LowerBoundReport bounds = lower_bounds(instance, travel, lb);
  const double lb_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const LowerBound& b : bounds.bounds)
    fmt::print("{:<22} {:<8}   bound {:<46} {:12.2f}  bound/opt {:.4f}\n", instance.name(), to_string(o), b.name,
               b.value, b.value / optimum);
  fmt::print("{:<22} {:<8}   bounds time {:.3f} s, best: {}\n", instance.name(), to_string(o), lb_time, bounds.best.name);
  if (!with_milp) return;
  MilpOptions m;
  m.objective = o;
  m.time_limit_s = milp_seconds;
  m.max_nodes = 0;  // the time limit alone
  m.tie_break = false;
  const MilpResult milp = solve_milp(instance, travel, m);
  const double gap = milp.incumbent > 0 ? 100.0 * (milp.incumbent - milp.best_bound) / milp.incumbent : 0.0;
  fmt::print("{:<22} {:<8} milp-cbc  {:<10} incumbent {:10.2f}  bound {:10.2f}  root LP {:10.2f}  gap {:6.2f} %  "
             "nodes {}  time {:7.2f} s  (exact {:.2f})\n",
             instance.name(), to_string(o), to_string(milp.solve.status), milp.incumbent, milp.best_bound,
             milp.root_bound, gap, milp.nodes, milp.solve.runtime_s, optimum);
}

// The generated obstacle-free scenario with the mission model's fields, drawn from `seed`: priorities 9 / 3 / 1
// (a fifth, a third, the rest), a deadline on every third task at twice the fastest direct arrival plus 10
// minutes, 3 sorties per vehicle, turnarounds of 300 s (air) and 600 s (ground), and payloads scaled by
// `payload_share` of the generator's (0.6: the load needs several sorties; 1: more subsets fit a sortie,
// so the DP's tables are fuller), ranges by `range_share` (3: nearly every subset is one sortie's worth of
// range, the DP's hardest case).
Instance mission_like(int tasks, int uavs, int ugvs, std::uint64_t seed, double payload_share, double range_share) {
  GeneratorOptions g;
  g.tasks = tasks;
  g.uavs = uavs;
  g.ugvs = ugvs;
  g.obstacles = 0;
  g.seed = seed;
  g.name = fmt::format("mission-like-{}-s{}-p{:g}-r{:g}", tasks, seed, payload_share, range_share);
  Instance::Data d = generate_scenario(g).data();
  Rng rng(seed);
  double fastest = 0.0;
  for (const VehicleType& t : d.vehicle_types) fastest = std::max(fastest, t.speed_mps);
  double heaviest = 0.0;
  for (const Task& t : d.tasks) heaviest = std::max(heaviest, t.demand_kg);
  for (std::size_t k = 0; k < d.tasks.size(); ++k) {
    Task& t = d.tasks[k];
    const double u = rng.uniform(0.0, 1.0);
    t.priority = u < 0.2 ? 9.0 : u < 0.5 ? 3.0 : 1.0;
    if (k % 3 == 0) t.deadline_s = 2.0 * geometry::distance(d.base, t.position) / fastest + 600.0;
  }
  for (VehicleType& t : d.vehicle_types) {
    t.sorties = 3;
    t.turnaround_s = t.kind == VehicleKind::air ? 300.0 : 600.0;
    t.payload_kg *= payload_share;
    t.range_m *= range_share;
  }
  // Every task stays within some payload: the heaviest fits the largest.
  double largest = 0.0;
  for (const VehicleType& t : d.vehicle_types) largest = std::max(largest, t.payload_kg);
  if (largest < heaviest)
    for (VehicleType& t : d.vehicle_types)
      if (t.payload_kg == largest) t.payload_kg = heaviest;
  return Instance(std::move(d));
}

void mission_run(const Instance& instance) {
  const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
  for (Objective o : {Objective::makespan, Objective::distance, Objective::latency}) {
    const SolveResult dp = solve_exact_dp(instance, travel, {o});
    std::size_t sorties = 0, vehicles = 0;
    for (std::size_t v = 0; v < dp.assignment.routes.size(); ++v) {
      if (dp.assignment.routes[v].empty()) continue;
      ++vehicles;
      sorties += std::max<std::size_t>(1, dp.assignment.sorties_of(v).size());
    }
    fmt::print("{:<30} {:<8} exact-dp  {:<10} makespan {:10.2f} s  distance {:10.2f} m  latency {:12.2f} s  "
               "{} sorties on {} vehicles  time {:7.3f} s\n",
               instance.name(), to_string(o), to_string(dp.status), dp.cost.makespan_s, dp.cost.total_distance_m,
               dp.cost.weighted_latency_s, sorties, vehicles, dp.runtime_s);
    if (dp.status != PlanStatus::optimal) continue;
    const double optimum = value_of(dp, o);
    const auto start = std::chrono::steady_clock::now();
    LowerBoundOptions lb{o};
    lb.upper_bound = optimum;
    const LowerBoundReport bounds = lower_bounds(instance, travel, lb);
    const double lb_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const LowerBound& b : bounds.bounds)
      fmt::print("{:<22} {:<8}   bound {:<46} {:12.2f}  bound/opt {:.4f}\n", instance.name(), to_string(o), b.name,
                 b.value, b.value / optimum);
    fmt::print("{:<22} {:<8}   bounds time {:.3f} s, best: {}\n", instance.name(), to_string(o), lb_time, bounds.best.name);
  }
}

int mission_protocol() {
  for (std::uint64_t seed : {1, 2, 3})
    for (double payload_share : {0.6, 1.0}) mission_run(mission_like(12, 3, 2, seed, payload_share, 1.0));
  mission_run(mission_like(12, 3, 2, 1, 1.0, 3.0));
  mission_run(mission_like(12, 3, 2, 1, 10.0, 10.0));
  return 0;
}

}  // namespace

void bounds_only(const Instance& instance, const TravelMatrices& travel, Objective o) {
  const auto start = std::chrono::steady_clock::now();
  const LowerBoundReport bounds = lower_bounds(instance, travel, {o});
  const double lb_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const LowerBound& b : bounds.bounds)
    fmt::print("{:<22} {:<8}   bound {:<46} {:12.2f}\n", instance.name(), to_string(o), b.name, b.value);
  fmt::print("{:<22} {:<8}   bounds time {:.3f} s, best: {}\n", instance.name(), to_string(o), lb_time, bounds.best.name);
}

int bounds_protocol() {
  for (int tasks : {8, 10, 12, 15}) {
    const Instance instance = paper_like(tasks, 1);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
    for (Objective o : {Objective::makespan, Objective::distance}) run(instance, travel, o, 0.0, false);
  }
  for (const char* file : {"paper-15.json", "paper-30.json", "paper-60.json"}) {
    const Instance instance = load_instance(std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/" + file);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    for (Objective o : {Objective::makespan, Objective::distance}) {
      if (instance.num_tasks() <= 16)
        run(instance, travel, o, 0.0, false);
      else
        bounds_only(instance, travel, o);
    }
  }
  return 0;
}

// The CVRPLIB files of the A, E and P sets (the copies in tests/data/benchmarks/cvrp) with their published optima.
struct KnownCvrp {
  const char* file;
  int vehicles;
  double optimum;
};
constexpr KnownCvrp known_cvrp[] = {
    {"A-n32-k5", 5, 784},  {"A-n33-k5", 5, 661},  {"A-n37-k6", 6, 949}, {"E-n13-k4", 4, 247},
    {"E-n22-k4", 4, 375},  {"E-n23-k3", 3, 569},  {"E-n30-k3", 3, 534}, {"P-n16-k8", 8, 450},
    {"P-n19-k2", 2, 212},  {"P-n20-k2", 2, 216},  {"P-n22-k8", 8, 603},
};

int column_generation_protocol(double seconds, std::size_t ng_size) {
  ColumnGenerationOptions cg;
  cg.time_limit_s = seconds;
  cg.ng_size = ng_size;
  fmt::print("column generation, ng {}, time limit {:g} s\n", cg.ng_size, seconds);
  fmt::print("{:<10} {:>5} {:>9} {:>11} {:>7} {:>10} {:>7} {:>8} {:>8}\n", "instance", "tasks", "optimum", "cg_bound",
             "gap_%", "converged", "rounds", "routes", "time_s");
  for (const KnownCvrp& k : known_cvrp) {
    const Instance instance = read_benchmark(std::string(RESCUEPLAN_PROJECT_DIR) + "/tests/data/benchmarks/cvrp/" + k.file + ".vrp",
                                             {k.vehicles, EuclideanRule::rounded});
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    const ColumnGenerationResult r = column_generation_distance_bound(instance, travel, cg);
    fmt::print("{:<10} {:>5} {:>9.0f} {:>11.2f} {:>7.2f} {:>10} {:>7} {:>8} {:>8.2f}\n", k.file, instance.num_tasks(),
               k.optimum, r.bound, 100.0 * (k.optimum - r.bound) / k.optimum, r.converged ? "yes" : "no",
               r.exact_rounds, r.columns, r.runtime_s);
  }
  for (const char* file : {"paper-30.json", "paper-60.json"}) {
    const Instance instance = load_instance(std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/" + file);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    for (Objective o : {Objective::distance, Objective::makespan}) {
      LowerBoundOptions lb{o};
      const LowerBoundReport others = lower_bounds(instance, travel, lb);
      const ColumnGenerationResult r =
          o == Objective::distance
              ? column_generation_distance_bound(instance, travel, cg)
              : column_generation_makespan_bound(instance, travel, cg, others.best.value,
                                                 std::numeric_limits<double>::infinity());
      fmt::print("{} {}: best other bound {:.2f} ({}), column generation {}\n", file, to_string(o),
                 others.best.value, others.best.name, r.summary());
    }
  }
  return 0;
}

// Branch-and-price as `solve --allocation bnp` runs it (pipeline/methods.cpp): from the memetic's distance
// plan, unless BNP_START=none, within one time limit for both.
BranchAndPriceResult branch_and_price_from_start(const Instance& instance, const TravelMatrices& travel,
                                                 BranchAndPriceOptions o, double& start_cost) {
  start_cost = std::numeric_limits<double>::quiet_NaN();
  const char* start = std::getenv("BNP_START");
  if (start != nullptr && std::string(start) == "none") return solve_branch_and_price(instance, travel, o);
  const auto began = std::chrono::steady_clock::now();
  heuristics::memetic::MemeticOptions m = heuristics::memetic::start_plan_options({}, o.time_limit_s);
  m.seed = 1;
  Rng rng(1);
  const SolveResult plan = heuristics::memetic::solve_memetic(instance, travel, m, rng);
  start_cost = plan.cost.total_distance_m;
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  o.time_limit_s = std::max(o.time_limit_s - spent, 1e-3);
  BranchAndPriceResult r = solve_branch_and_price(instance, travel, o, &plan.assignment);
  r.solve.runtime_s += spent;
  return r;
}

int branch_and_price_protocol(double seconds, bool cuts, const std::vector<std::string>& only) {
  BranchAndPriceOptions o;
  o.time_limit_s = seconds;
  if (const char* e = std::getenv("BNP_ENUMERATION")) o.route_enumeration = std::atoi(e) != 0;
  if (const char* e = std::getenv("BNP_NG")) o.ng_size = static_cast<std::size_t>(std::atoi(e));
  if (const char* e = std::getenv("BNP_NG_MAX")) o.ng_max_size = static_cast<std::size_t>(std::atoi(e));
  if (const char* e = std::getenv("BNP_ENUM_LABELS")) o.max_enumeration_labels = static_cast<std::size_t>(std::atoll(e));
  o.capacity_cuts = cuts;
  if (const char* rounds = std::getenv("BNP_NODE_CUT_ROUNDS")) o.cut_rounds_node = static_cast<std::size_t>(std::atoi(rounds));
  if (const char* rounds = std::getenv("BNP_ROOT_CUT_ROUNDS")) o.cut_rounds_root = static_cast<std::size_t>(std::atoi(rounds));
  if (const char* per = std::getenv("BNP_CUTS_PER_ROUND")) o.cuts_per_round = static_cast<std::size_t>(std::atoi(per));
  if (const char* rows = std::getenv("BNP_SUBSET_ROWS")) o.max_subset_row_cuts = static_cast<std::size_t>(std::atoi(rows));
  o.subset_row_cuts = cuts && o.max_subset_row_cuts > 0;
  fmt::print("branch-and-price, ng {}, capacity cuts {}, subset-row cuts up to {}, route enumeration {}, time limit "
             "{:g} s\n", o.ng_size, cuts ? "on" : "off", o.subset_row_cuts ? o.max_subset_row_cuts : 0,
             o.route_enumeration ? "on" : "off", seconds);
  fmt::print("{:<10} {:>5} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>7} {:>6} {:>4} {:>5} {:>7} {:>8}\n", "instance",
             "tasks", "optimum", "status", "start", "cost", "bound", "root", "root_nc", "nodes", "cuts", "sr", "enum",
             "routes", "time_s");
  for (const KnownCvrp& k : known_cvrp) {
    if (!only.empty() && std::find(only.begin(), only.end(), k.file) == only.end()) continue;
    const Instance instance = read_benchmark(std::string(RESCUEPLAN_PROJECT_DIR) + "/tests/data/benchmarks/cvrp/" + k.file + ".vrp",
                                             {k.vehicles, EuclideanRule::rounded});
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    double start = 0.0;
    const BranchAndPriceResult r = branch_and_price_from_start(instance, travel, o, start);
    fmt::print("{:<10} {:>5} {:>9.0f} {:>9} {:>9.2f} {:>9.2f} {:>9.2f} {:>9.2f} {:>8.2f} {:>7} {:>6} {:>4} {:>5} {:>7} {:>8.2f}\n",
               k.file, instance.num_tasks(), k.optimum, to_string(r.solve.status), start, r.solve.cost.total_distance_m,
               r.bound, r.root_bound, r.root_bound_without_cuts, r.nodes, r.cuts, r.subset_row_cuts, r.enumerated_nodes,
               r.enumerated_routes, r.solve.runtime_s);
    if (std::getenv("BNP_SUMMARY")) fmt::print(stderr, "{}: {}\n", k.file, r.summary());
    std::fflush(stdout);
  }
  for (const std::string file : {"paper-30", "paper-60"}) {
    if (!only.empty() && std::find(only.begin(), only.end(), file) == only.end()) continue;
    const Instance instance = load_instance(std::string(RESCUEPLAN_PROJECT_DIR) + "/data/scenarios/" + file + ".json");
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
    double start = 0.0;
    const BranchAndPriceResult r = branch_and_price_from_start(instance, travel, o, start);
    fmt::print("{} distance: start {:.2f}, {}\n", file, start, r.summary());
    std::fflush(stdout);
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "bnp")
    return branch_and_price_protocol(argc > 2 ? std::atof(argv[2]) : 60.0, argc > 3 ? std::atoi(argv[3]) != 0 : true,
                                     std::vector<std::string>(argv + std::min(argc, 4), argv + argc));
  if (argc > 1 && std::string(argv[1]) == "bounds") return bounds_protocol();
  if (argc > 1 && std::string(argv[1]) == "cg") 
    return column_generation_protocol(argc > 2 ? std::atof(argv[2]) : 60.0,
                                      argc > 3 ? static_cast<std::size_t>(std::atoi(argv[3])) : 8);
  if (argc > 1 && std::string(argv[1]) == "mission") return mission_protocol();
  const double milp_seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  fmt::print("exact_bench: MILP time limit {:g} s\n", milp_seconds);
  for (const char* file : {"E-n13-k4.vrp", "P-n16-k8.vrp"}) {
    const Instance instance = read_benchmark(std::string(RESCUEPLAN_SHARED_DIR) + "/benchmarks/cvrp/" + file, {});
    run(instance, travel_matrices(instance, DistanceModel::geodesic), Objective::distance, milp_seconds, true);
  }
  for (int tasks : {8, 10, 12, 15}) {
    const Instance instance = paper_like(tasks, 1);
    const TravelMatrices travel = travel_matrices(instance, DistanceModel::euclidean);
    for (Objective o : {Objective::makespan, Objective::distance}) run(instance, travel, o, milp_seconds, tasks == 15);
  }
  return 0;
}
