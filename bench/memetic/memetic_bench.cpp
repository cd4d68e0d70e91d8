// Memetic solver benchmark (docs/BENCHMARKS.md, "Memetic"): a plain table, not Google Benchmark, since
// the quantities are solution quality over seeds at a fixed time budget.
//   memetic_bench small [seeds] [time_s]   12-15-task scenarios, both objectives, vs the exact DP optimum
//   memetic_bench paper [seeds] [time_s]   paper-30/60 and a tight 30-task scenario vs EGA (Eq. 5 and makespan) + CMA-ES
//   memetic_bench cvrp  [seeds] [time_s]   CVRPLIB, total distance, rounded
//   memetic_bench mtsp  [seeds] [time_s]   mTSPLib min-max, real distances
//   memetic_bench mission [seeds] [time_s] mission-15/30/60 (sorties, deadlines), latency and makespan objectives
//   memetic_bench x [seeds] [time_s] [max_n] [min_n] X set (Uchoa et al.), min_n to max_n customers, total distance, rounded,
//                                          fleet ceil(1.3 x demand / capacity) + 3, gaps to the best known
//   memetic_bench large [seeds] [time_s] [tasks] a generated scenario (tasks, 0.32 x tasks UAVs, 0.16 x tasks
//                                          UGVs, 80 obstacles, seed 1), makespan (--distance: total distance): wall time, offspring, when
//                                          the first offspring came
// Seeds are 1..seeds (--first-seed N: the x set's are N..N + seeds - 1, to add seeds to a table); the Rng
// of a run is Rng(seed). --no-swap-star anywhere: the memetic without SWAP*;
// --islands N anywhere: N islands in parallel (docs/heuristics.md, "Islands"); --batch N, --threads N:
// offspring per batch and threads that educate it (docs/heuristics.md, "Offspring in batches"; the
// defaults otherwise); --offspring N: the x set and
// the mission scenarios stop after N offspring, not at time_s (a fixed amount of work, to time the search
// under perf stat; mission then also prints the CPU seconds of the process per run; large then runs that
// many offspring too); --fingerprint: x, mission and large also print, per run, to stderr, the offspring, the
// result's exact costs and a hash of its routes and of its best-so-far curve (without the times), so that
// a change meant to keep the search's trajectory can be checked with cmp on a fixed amount of work;
// --curve: x also prints, per run, to stderr, every improvement of the best feasible solution (offspring,
// seconds, distance), to compare two searches over the whole run; --restart-after N:
// MemeticOptions::restart_after; --distance: large minimises total distance (a mixed fleet under that
// objective), not the makespan.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <string>
#include <vector>

#include "formulation/benchmark_io.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/lower_bounds.h"
#include "formulation/scenario_generator.h"
#include "formulation/scenario_io.h"
#include "formulation/travel_matrices.h"
#include "heuristics/genetic_algorithm.h"
#include "heuristics/memetic/memetic.h"
#include "heuristics/sequencing.h"

using namespace rescueplan;
using namespace rescueplan::heuristics;
using memetic::MemeticOptions;

namespace {

// The shared directory beside the checkout; RESCUEPLAN_SHARED in the environment overrides it (a git
// worktree sits one level deeper than the checkout it came from).
const std::string benchmarks = std::string(std::getenv("RESCUEPLAN_SHARED") ? std::getenv("RESCUEPLAN_SHARED") : RESCUEPLAN_SHARED_DIR) + "/benchmarks/";

// The defaults, but for SWAP*, which --no-swap-star (anywhere on the command line) turns off to compare,
// and the islands, which --islands N sets.
bool use_swap_star = true;
int islands = 1;
int batch = 0, threads = -1;       // --batch N, --threads N: MemeticOptions::offspring_batch, threads (else defaults)
int first_seed = 1;                 // --first-seed N: the x set's seeds are N..N + seeds - 1
std::int64_t restart_after = -1;    // --restart-after N: MemeticOptions::restart_after (else the default)
std::int64_t fixed_offspring = 0;  // --offspring N: x, mission and large stop after N offspring instead of at time_s
bool fingerprint = false;          // --fingerprint: print each run's fingerprint (below) to stderr
bool curve = false;                // --curve: print each run's improvements (print_curve) to stderr
Objective large_objective = Objective::makespan;  // --distance: large minimises total distance instead
MemeticOptions bench_options() {
  MemeticOptions o;
  o.swap_star = use_swap_star;
  o.islands = islands;
  if (batch > 0) o.offspring_batch = batch;
  if (threads >= 0) o.threads = threads;
  if (restart_after >= 0) o.restart_after = restart_after;
  return o;
}

// FNV-1a over 64-bit words.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::uint64_t x) {
    for (int k = 0; k < 8; ++k) h = (h ^ ((x >> (8 * k)) & 0xff)) * 1099511628211ull;
  }
  void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    add(bits);
  }
};

// One line per run: what a change that keeps the trajectory must leave bit for bit alike (the curve's
// times excepted: they are the clock's).
void print_fingerprint(const std::string& label, int seed, const memetic::MemeticResult& m) {
  if (!fingerprint) return;
  Fnv routes, curve;
  for (const auto& route : m.result.assignment.routes) {
    routes.add(static_cast<std::uint64_t>(route.size()));
    for (std::size_t t : route) routes.add(static_cast<std::uint64_t>(t));
  }
  for (const memetic::CurvePoint& p : m.curve) {
    curve.add(static_cast<std::uint64_t>(p.iteration));
    curve.add(p.makespan_s);
    curve.add(p.total_distance_m);
    curve.add(p.weighted_latency_s);
  }
  std::fprintf(stderr, "fp %s seed=%d offspring=%lld restarts=%d distance=%.17g makespan=%.17g latency=%.17g routes=%016llx curve=%016llx(%zu)\n",
               label.c_str(), seed, static_cast<long long>(m.iterations), m.restarts, m.result.cost.total_distance_m,
               m.result.cost.makespan_s, m.result.cost.weighted_latency_s, static_cast<unsigned long long>(routes.h),
               static_cast<unsigned long long>(curve.h), m.curve.size());
}

// With --curve, every improvement of the best feasible solution: when it came (offspring, seconds) and its
// distance, so that two searches can be set side by side over the whole run and not at its end alone.
void print_curve(const std::string& label, int seed, const memetic::MemeticResult& m) {
  if (!curve) return;
  for (const memetic::CurvePoint& p : m.curve)
    std::fprintf(stderr, "curve %s seed=%d offspring=%lld time=%.2f distance=%.17g\n", label.c_str(), seed,
                 static_cast<long long>(p.iteration), p.time_s, p.total_distance_m);
}

// A gap of -1e-13 % is rounding in the sums, not a run below the optimum; print it as 0.
double clean(double percent) { return std::abs(percent) < 1e-9 ? 0.0 : percent; }

double value_of(const SolveResult& r, Objective o) {
  return o == Objective::makespan ? r.cost.makespan_s : r.cost.total_distance_m;
}

struct Stats {
  double mean = 0, best = 1e300, worst = -1e300, time = 0;
  int feasible = 0;
};

Stats run_seeds(const Instance& inst, const TravelMatrices& tm, MemeticOptions o, int seeds, std::vector<double>* values = nullptr) {
  Stats s;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.seed = seed;
    Rng rng(static_cast<std::uint64_t>(seed));
    const SolveResult r = memetic::solve_memetic(inst, tm, o, rng);
    const double v = value_of(r, o.objective);
    s.feasible += r.status == PlanStatus::feasible;
    s.mean += v / seeds;
    s.best = std::min(s.best, v);
    s.worst = std::max(s.worst, v);
    s.time += r.runtime_s / seeds;
    if (values) values->push_back(v);
  }
  return s;
}

// known-values.csv: (instance, problem, vehicles) -> value
std::map<std::string, double> known_values() {
  std::map<std::string, double> out;
  std::ifstream in(benchmarks + "known-values.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() >= 5) out[f[0] + "/" + f[1] + "/" + f[2]] = std::stod(f[4]);
  }
  return out;
}

// No makespan is below the longest round trip base -> task -> base of the fastest type able to serve it:
// the round-trip bound of exact::lower_bounds.
double round_trip_bound(const Instance& inst, const TravelMatrices& tm) {
  exact::LowerBoundOptions o;
  o.objective = Objective::makespan;
  o.max_enumerated_tasks = 0;  // the cheap bounds are enough here
  for (const exact::LowerBound& b : exact::lower_bounds(inst, tm, o).bounds)
    if (b.name == "round-trip") return b.value;
  throw std::logic_error("lower_bounds gave no round-trip bound");
}

Instance generated(int tasks, int uavs, int ugvs, std::uint64_t seed) {
  GeneratorOptions g;
  g.tasks = tasks;
  g.uavs = uavs;
  g.ugvs = ugvs;
  g.seed = seed;
  return generate_scenario(g);
}

// The reference is the proven optimum of solve_exact_dp; a hit is a run within 1e-6 relative of it. A run
// below the optimum would be a bug in one of the two solvers and is reported as such.
void small(int seeds, double time_s) {
  std::vector<Instance> instances;
  instances.push_back(read_scenario("data/scenarios/paper-15.json"));
  instances.push_back(generated(12, 10, 5, 1));
  instances.push_back(generated(15, 3, 2, 2));
  instances.push_back(generated(15, 3, 2, 3));
  instances.push_back(generated(13, 3, 2, 4));
  instances.push_back(generated(15, 3, 2, 5));
  instances.push_back(generated(14, 3, 2, 6));
  std::printf("| Instance | Tasks | Fleet | Objective | Round-trip bound | Proven optimum | Optimum above round trip | DP s | Hits (of %d) | Mean | Best | Worst | Mean gap %% | Mean time s |\n", seeds);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int pairs = 0, pairs_met = 0;
  for (const Instance& inst : instances) {
    const TravelMatrices tm = travel_matrices(inst, DistanceModel::geodesic);
    for (Objective obj : {Objective::makespan, Objective::distance}) {
      const SolveResult dp = exact::solve_exact_dp(inst, tm, exact::ExactDpOptions{obj, 16});
      if (dp.status != PlanStatus::optimal) {
        std::printf("| %s | exact DP: %s |\n", inst.name().c_str(), dp.reason.c_str());
        continue;
      }
      const double opt = value_of(dp, obj);
      MemeticOptions o = bench_options();
      o.objective = obj;
      o.time_limit_s = time_s;
      std::vector<double> values;
      const Stats s = run_seeds(inst, tm, o, seeds, &values);
      int hits = 0;
      for (double v : values) {
        hits += std::abs(v - opt) <= 1e-6 * opt;
        if (v < opt * (1 - 1e-6)) std::fprintf(stderr, "BUG: %s %s run %.6f below the proven optimum %.6f\n", inst.name().c_str(), to_string(obj), v, opt);
      }
      ++pairs;
      pairs_met += hits * 10 >= 9 * seeds;
      const auto& types = inst.vehicle_types();
      char rt[32] = "-", above[32] = "-";
      if (obj == Objective::makespan) {
        const double b = round_trip_bound(inst, tm);
        std::snprintf(rt, sizeof rt, "%.2f", b);
        std::snprintf(above, sizeof above, "%.1f %%", 100.0 * (opt / b - 1.0));
      }
      std::printf("| %s | %zu | %d+%d | %s | %s | %.2f | %s | %.2f | %d | %.2f | %.2f | %.2f | %.3f | %.2f |\n", inst.name().c_str(), inst.num_tasks(),
                  types[0].count, types[1].count, to_string(obj), rt, opt, above, dp.runtime_s, hits, s.mean, s.best, s.worst,
                  clean(100.0 * (s.mean / opt - 1.0)), s.time);
      std::fflush(stdout);
    }
  }
  std::printf("\n%d of %d instance-objective pairs reach the proven optimum in at least 9 of 10 of the seeds\n", pairs_met, pairs);
}

struct PaperCase {
  std::string label;
  Instance instance;
};

void paper(int seeds, double time_s) {
  std::vector<PaperCase> cases;
  cases.push_back({"paper-30", read_scenario("data/scenarios/paper-30.json")});
  cases.push_back({"paper-60", read_scenario("data/scenarios/paper-60.json")});
  // The tightest of these fleets the generator finds feasible (payload and range, by a constructive
  // assignment) for 30 tasks, seed 7: with 6 vehicles for 30 tasks the round-trip bound is slack.
  for (const auto& [uavs, ugvs] : std::vector<std::pair<int, int>>{{4, 2}, {5, 2}, {5, 3}, {6, 3}, {7, 3}, {8, 4}}) {
    try {
      cases.push_back({"generated-30-s7 (tight)", generated(30, uavs, ugvs, 7)});
      break;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "%d+%d: %s\n", uavs, ugvs, e.what());
    }
  }
  // Two baselines, same seeds: the paper-faithful EGA (fitness = total distance, Eq. 5) and the same EGA with
  // fitness = makespan, each followed by CMA-ES sequencing. The 20 % target is against the first.
  std::printf("| Instance | Fleet | Lower bound (s) | EGA (Eq. 5) + CMA-ES mean / best / worst (s) | EGA (makespan) + CMA-ES mean / best / worst (s) | Memetic mean / best / worst (s) | Feasible (Eq. 5, makespan, memetic) | Memetic below EGA (Eq. 5) | Memetic below EGA (makespan) | Memetic mean gap to bound |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const PaperCase& c : cases) {
    const Instance& inst = c.instance;
    const TravelMatrices tm = travel_matrices(inst, DistanceModel::geodesic);
    const auto baseline = [&](Objective fitness) {
      Stats ega;
      for (int seed = 1; seed <= seeds; ++seed) {
        EgaOptions eo;
        eo.ga.objective = fitness;
        eo.ga.seed = seed;
        Rng rng(static_cast<std::uint64_t>(seed));
        const SolveResult a = allocate_ega(inst, tm, eo, rng).result;
        const SolveResult r = sequence_solution(inst, tm, a, SequencingOptions{}, rng);
        ega.feasible += r.status == PlanStatus::feasible;
        ega.mean += r.cost.makespan_s / seeds;
        ega.best = std::min(ega.best, r.cost.makespan_s);
        ega.worst = std::max(ega.worst, r.cost.makespan_s);
        ega.time += (a.runtime_s + r.runtime_s) / seeds;
      }
      return ega;
    };
    const Stats paper_ega = baseline(Objective::distance), makespan_ega = baseline(Objective::makespan);
    MemeticOptions o = bench_options();
    o.time_limit_s = time_s;
    const Stats m = run_seeds(inst, tm, o, seeds);
    exact::LowerBoundOptions lo;
    lo.objective = Objective::makespan;
    lo.upper_bound = m.best;
    const exact::LowerBoundReport lb = exact::lower_bounds(inst, tm, lo);
    const auto& types = inst.vehicle_types();
    std::printf("| %s | %zu tasks, %d+%d | %.1f (%s; round trip %.1f) | %.1f / %.1f / %.1f | %.1f / %.1f / %.1f | %.1f / %.1f / %.1f | %d, %d, %d of %d | %.1f %% | %.1f %% | %.1f %% |\n",
                c.label.c_str(), inst.num_tasks(), types[0].count, types[1].count, lb.best.value, lb.best.name.c_str(), round_trip_bound(inst, tm),
                paper_ega.mean, paper_ega.best, paper_ega.worst, makespan_ega.mean, makespan_ega.best, makespan_ega.worst, m.mean, m.best, m.worst,
                paper_ega.feasible, makespan_ega.feasible, m.feasible, seeds, 100.0 * (1.0 - m.mean / paper_ega.mean),
                100.0 * (1.0 - m.mean / makespan_ega.mean), std::max(0.0, 100.0 * (m.mean / lb.best.value - 1.0)));
    std::fflush(stdout);
  }
}

void cvrp(int seeds, double time_s) {
  const auto known = known_values();
  std::printf("| Instance | Optimum | Mean | Best | Worst | Mean gap %% | Mean time s |\n|---|---|---|---|---|---|---|\n");
  double gap_sum = 0;
  int count = 0;
  for (const char* name : {"A-n32-k5", "A-n33-k5", "A-n37-k6", "E-n13-k4", "E-n22-k4", "E-n23-k3", "E-n30-k3",
                           "P-n16-k8", "P-n19-k2", "P-n20-k2", "P-n22-k8"}) {
    std::string key;
    double opt = 0;
    for (const auto& [k, v] : known)
      if (k.rfind(std::string(name) + "/cvrp/", 0) == 0) key = k, opt = v;
    const int vehicles = std::stoi(key.substr(key.rfind('/') + 1));
    const Instance inst = read_benchmark(benchmarks + "cvrp/" + name + ".vrp", {vehicles, EuclideanRule::rounded});
    const TravelMatrices tm = travel_matrices(inst, DistanceModel::geodesic);
    MemeticOptions o = bench_options();
    o.objective = Objective::distance;
    o.time_limit_s = time_s;
    const Stats s = run_seeds(inst, tm, o, seeds);
    const double gap = clean(100.0 * (s.mean - opt) / opt);
    gap_sum += gap;
    ++count;
    std::printf("| %s | %.0f | %.1f | %.0f | %.0f | %.2f | %.2f |\n", name, opt, s.mean, s.best, s.worst, gap, s.time);
    std::fflush(stdout);
  }
  std::printf("\nMean gap over %d instances: %.3f %%\n", count, clean(gap_sum / count));
}

void mtsp(int seeds, double time_s) {
  const auto known = known_values();
  std::printf("| Instance | m | Best-known | Mean | Best | Worst | Mean gap %% | Mean time s |\n|---|---|---|---|---|---|---|---|\n");
  double gap_sum = 0;
  int count = 0;
  for (const char* name : {"eil51", "berlin52", "eil76", "rat99"}) {
    for (int m : {2, 3, 5, 7}) {
      const double bk = known.at(std::string(name) + "/mtsp-minmax/" + std::to_string(m));
      const Instance inst = read_benchmark(benchmarks + "tsp/" + name + ".tsp", {m, EuclideanRule::real});
      const TravelMatrices tm = travel_matrices(inst, DistanceModel::geodesic);
      MemeticOptions o = bench_options();
      o.objective = Objective::makespan;
      o.time_limit_s = time_s;
      const Stats s = run_seeds(inst, tm, o, seeds);
      const double gap = clean(100.0 * (s.mean - bk) / bk);
      gap_sum += gap;
      ++count;
      std::printf("| %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", name, m, bk, s.mean, s.best, s.worst, gap, s.time);
      std::fflush(stdout);
    }
  }
  std::printf("\nMean gap over %d instances: %.3f %%\n", count, clean(gap_sum / count));
}

}  // namespace

// The mission model: per scenario and objective, the latency and makespan of the plans over seeds, how many
// keep every deadline, the offspring generated and the run time.
void mission(int seeds, double time_s) {
  std::vector<PaperCase> cases;
  cases.push_back({"mission-15", read_scenario("tests/data/mission/mission-15.json")});
  cases.push_back({"mission-30", read_scenario("data/scenarios/mission-30.json")});
  cases.push_back({"mission-60", read_scenario("data/scenarios/mission-60.json")});
  std::printf("| Scenario | Objective | Feasible | Latency mean / best / worst (s) | Makespan mean / best / worst (s) | Offspring mean | Time mean (s) | CPU mean (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const PaperCase& c : cases) {
    const TravelMatrices tm = travel_matrices(c.instance, DistanceModel::geodesic);
    for (Objective objective : {Objective::latency, Objective::makespan}) {
      Stats latency, makespan;
      double offspring = 0.0, cpu = 0.0;
      for (int seed = 1; seed <= seeds; ++seed) {
        MemeticOptions o = bench_options();
        o.objective = objective;
        o.time_limit_s = time_s;
        if (fixed_offspring > 0) {  // the same work on any machine: for timing the search itself
          o.time_limit_s = 0.0;
          o.max_iterations = fixed_offspring;
        }
        o.seed = seed;
        Rng rng(static_cast<std::uint64_t>(seed));
        const std::clock_t cpu_start = std::clock();
        const memetic::MemeticResult m = memetic::run_memetic(c.instance, tm, o, rng);
        print_fingerprint(c.label + "/" + to_string(objective), seed, m);
        cpu += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC / seeds;
        const SolveResult& r = m.result;
        const bool ok = r.status == PlanStatus::feasible;
        latency.feasible += ok;
        latency.mean += r.cost.weighted_latency_s / seeds;
        latency.best = std::min(latency.best, r.cost.weighted_latency_s);
        latency.worst = std::max(latency.worst, r.cost.weighted_latency_s);
        makespan.mean += r.cost.makespan_s / seeds;
        makespan.best = std::min(makespan.best, r.cost.makespan_s);
        makespan.worst = std::max(makespan.worst, r.cost.makespan_s);
        latency.time += r.runtime_s / seeds;
        offspring += static_cast<double>(m.iterations) / seeds;
      }
      std::printf("| %s | %s | %d of %d | %.1f / %.1f / %.1f | %.1f / %.1f / %.1f | %.0f | %.2f | %.2f |\n", c.label.c_str(),
                  to_string(objective), latency.feasible, seeds, latency.mean, latency.best, latency.worst,
                  makespan.mean, makespan.best, makespan.worst, offspring, latency.time, cpu);
      std::fflush(stdout);
    }
  }
}

// The X set at a fixed fleet: ceil(1.3 x total demand / capacity) + 3 vehicles, so that the fleet never binds
// the best-known solutions (which may use more than the k of the name).
void x_set(int seeds, double time_s, int max_n, int min_n) {
  const auto known = known_values();
  std::printf("| Instance | Vehicles | Best known | Mean | Best | Worst | Mean gap %% | Best gap %% | Worst gap %% | Offspring mean | Mean time s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"X-n101-k25", "X-n153-k22", "X-n200-k36", "X-n303-k21", "X-n401-k29", "X-n502-k39", "X-n1001-k43"}) {
    const std::string file = benchmarks + "cvrp/" + name + ".vrp";
    const Instance probe = read_benchmark(file, {1, EuclideanRule::rounded});
    const int n = static_cast<int>(probe.num_tasks());
    if (n > max_n || n < min_n) continue;
    double demand = 0.0;
    for (const Task& t : probe.tasks()) demand += t.demand_kg;
    const int vehicles = static_cast<int>(std::ceil(1.3 * demand / probe.vehicle_types().front().payload_kg)) + 3;
    const Instance inst = read_benchmark(file, {vehicles, EuclideanRule::rounded});
    const TravelMatrices tm = travel_matrices(inst, DistanceModel::geodesic);
    const double bk = known.at(std::string(name) + "/cvrp/unlimited");
    Stats s;
    double offspring = 0.0;
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      MemeticOptions o = bench_options();
      o.objective = Objective::distance;
      o.time_limit_s = time_s;
      if (fixed_offspring > 0) {  // the same work on any machine: for timing the search itself
        o.time_limit_s = 0.0;
        o.max_iterations = fixed_offspring;
      }
      o.seed = seed;
      Rng rng(static_cast<std::uint64_t>(seed));
      const memetic::MemeticResult m = memetic::run_memetic(inst, tm, o, rng);
      print_fingerprint(name, seed, m);
      print_curve(name, seed, m);
      const double v = m.result.cost.total_distance_m;
      s.mean += v / seeds;
      s.best = std::min(s.best, v);
      s.worst = std::max(s.worst, v);
      s.time += m.result.runtime_s / seeds;
      offspring += static_cast<double>(m.iterations) / seeds;
    }
    const auto gap = [&](double v) { return clean(100.0 * (v - bk) / bk); };
    std::printf("| %s | %d | %.0f | %.1f | %.0f | %.0f | %.2f | %.2f | %.2f | %.0f | %.2f |\n", name, vehicles, bk, s.mean, s.best,
                s.worst, gap(s.mean), gap(s.best), gap(s.worst), offspring, s.time);
    std::fflush(stdout);
  }
}

// A generated scenario of the size the CLI meets in large missions: does the run keep its time limit, and
// how soon does the search leave its initial population?
void large(int seeds, double time_s, int tasks) {
  const auto t0 = std::chrono::steady_clock::now();
  GeneratorOptions g;
  g.tasks = tasks;
  g.uavs = tasks * 8 / 25;
  g.ugvs = tasks * 4 / 25;
  g.obstacles = 80;
  g.seed = 1;
  const Instance inst = generate_scenario(g);
  const TravelMatrices tm = travel_matrices(inst, DistanceModel::geodesic);
  std::printf("scenario: %d tasks, %d + %d vehicles, %.1f s to generate and build the matrices\n", tasks, g.uavs, g.ugvs,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::printf("| Seed | Limit s | Wall s | Offspring | First offspring s | Makespan s | Distance m | Status |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int seed = 1; seed <= seeds; ++seed) {
    MemeticOptions o = bench_options();
    o.objective = large_objective;
    o.time_limit_s = time_s;
    if (fixed_offspring > 0) {
      o.time_limit_s = 0.0;
      o.max_iterations = fixed_offspring;
    }
    o.seed = seed;
    Rng rng(static_cast<std::uint64_t>(seed));
    const auto start = std::chrono::steady_clock::now();
    const memetic::MemeticResult m = memetic::run_memetic(inst, tm, o, rng);
    print_fingerprint("large-" + std::to_string(tasks), seed, m);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double first = m.first_offspring_s;
    std::printf("| %d | %.1f | %.2f | %lld | %.2f | %.1f | %.0f | %s |\n", seed, time_s, wall, static_cast<long long>(m.iterations),
                first, m.result.cost.makespan_s, m.result.cost.total_distance_m, to_string(m.result.status));
    std::fflush(stdout);
  }
}

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int k = 0; k < argc; ++k) {
    if (std::string(argv[k]) == "--no-swap-star") use_swap_star = false;
    else if (std::string(argv[k]) == "--islands" && k + 1 < argc) islands = std::stoi(argv[++k]);
    else if (std::string(argv[k]) == "--batch" && k + 1 < argc) batch = std::stoi(argv[++k]);
    else if (std::string(argv[k]) == "--threads" && k + 1 < argc) threads = std::stoi(argv[++k]);
    else if (std::string(argv[k]) == "--first-seed" && k + 1 < argc) first_seed = std::stoi(argv[++k]);
    else if (std::string(argv[k]) == "--restart-after" && k + 1 < argc) restart_after = std::stoll(argv[++k]);
    else if (std::string(argv[k]) == "--offspring" && k + 1 < argc) fixed_offspring = std::stoll(argv[++k]);
    else if (std::string(argv[k]) == "--fingerprint") fingerprint = true;
    else if (std::string(argv[k]) == "--curve") curve = true;
    else if (std::string(argv[k]) == "--distance") large_objective = Objective::distance;
    else args.push_back(argv[k]);
  }
  argc = static_cast<int>(args.size());
  argv = args.data();
  const std::string mode = argc > 1 ? argv[1] : "small";
  const int seeds = argc > 2 ? std::stoi(argv[2]) : 10;
  const double time_s = argc > 3 ? std::stod(argv[3]) : 2.0;
  if (mode == "small") small(seeds, time_s);
  else if (mode == "paper") paper(seeds, time_s);
  else if (mode == "cvrp") cvrp(seeds, time_s);
  else if (mode == "mtsp") mtsp(seeds, time_s);
  else if (mode == "mission") mission(seeds, time_s);
  else if (mode == "x") x_set(seeds, time_s, argc > 4 ? std::stoi(argv[4]) : 1001, argc > 5 ? std::stoi(argv[5]) : 0);
  else if (mode == "large") large(seeds, time_s, argc > 4 ? std::stoi(argv[4]) : 1000);
  else {
    std::fprintf(stderr, "usage: memetic_bench small|paper|cvrp|mtsp|mission|x|large [seeds] [time_s] [size] [--no-swap-star] [--islands N] [--batch N] [--threads N] [--restart-after N] [--offspring N] [--fingerprint] [--curve] [--distance]\n");
    return 2;
  }
  return 0;
}
