#include "app/solve_options_cli.h"

#include <cstdint>

#include <fmt/format.h>

#include "app/number_checks.h"
#include "app/seed_option.h"
#include "pipeline/methods.h"

namespace rescueplan::app {

const char* const kWholeCommandTimeLimitHelp =
    "seconds for the whole command, 0 for none: after reading the scenario and the distance matrices the "
    "allocation (ga, ega, memetic, milp, bnp) gets what is left less a share kept for each later stage that runs "
    "(CMA-ES 12 %, certificate 8 %, paths 4 %, smoothing 22 %, validation and writing 4-5 %; docs/time-limits.md), "
    "CMA-ES keeps its best orders at its share, a lower bound not finished in time is left out of the "
    "certificate, and routes not smoothed in time keep their unsmoothed paths (a warning says how many); "
    "validation always runs. A run it stops is not reproducible";

void add_method_options(CLI::App& command, pipeline::SolveOptions& o, const std::string& time_limit_help) {
  using namespace pipeline;
  command
      .add_option_function<std::string>(
          "--allocation", [&o](const std::string& name) { o.allocation = *allocation_from_name(name); },
          "task allocation method")
      ->check(CLI::IsMember(allocation_names()))
      ->default_str(name_of(o.allocation));
  command
      .add_option_function<std::string>(
          "--sequencing",
          [&o](const std::string& name) { o.sequencing = name == "cmaes" ? Sequencing::cmaes : Sequencing::none; },
          "none, or cmaes (random-key CMA-ES per vehicle); default cmaes after ega, ga, kmeans and random, "
          "none after exact, milp, bnp, memetic and constructive, which order their routes themselves")
      ->check(CLI::IsMember({"none", "cmaes"}));
  command
      .add_option_function<std::string>(
          "--paths", [&o](const std::string& name) { o.paths = name == "rrt" ? LegKind::rrt : LegKind::geodesic; },
          "geodesic (exact), or rrt (OMPL Informed-RRT* per leg)")
      ->check(CLI::IsMember({"geodesic", "rrt"}))
      ->default_str(name_of(o.paths));
  command.add_option("--rrt-iterations", o.rrt.iterations, "RRT*: iterations per leg (reproducible); 0: use --rrt-time")
      ->capture_default_str();
  command.add_option("--rrt-time", o.rrt.time_budget_s, "RRT*: seconds per leg when --rrt-iterations is 0 (not reproducible)")
      ->check(positive_number)
      ->capture_default_str();
  command
      .add_option_function<std::string>(
          "--objective", [&o](const std::string& name) { o.objective = *objective_from_string(name); },
          "makespan, distance or latency (sum of priority x arrival); deadlines hold under each")
      ->check(CLI::IsMember({"makespan", "distance", "latency"}))
      ->default_str(to_string(o.objective));
  command
      .add_option_function<std::string>(
          "--distances",
          [&o](const std::string& name) {
            o.distances = name == "euclidean" ? DistanceModel::euclidean : DistanceModel::geodesic;
          },
          "what allocation sees: geodesic, or euclidean (the paper's Eq. 5)")
      ->check(CLI::IsMember({"geodesic", "euclidean"}))
      ->default_str(o.distances == DistanceModel::euclidean ? "euclidean" : "geodesic");
  add_seed_option(command, o.seed);
  command.add_option("--time-limit", o.time_limit_s, time_limit_help)->check(non_negative_number);
  // The GA and the EGA keep their own defaults (docs/heuristics.md); an option given sets both.
  const auto both = [&o](auto field) {
    return [&o, field](const auto& value) {
      o.ga.*field = value;
      o.ega.ga.*field = value;
    };
  };
  command.add_option_function<int>("--population", both(&heuristics::GaOptions::population), "GA/EGA population size")
      ->default_str(std::to_string(o.ga.population));
  command
      .add_option_function<int>(
          "--generations", [&o](int g) { o.ga.stop.max_generations = o.ega.ga.stop.max_generations = g; },
          "GA/EGA generations (G)")
      ->default_str(std::to_string(o.ga.stop.max_generations));
  command.add_option_function<int>("--tournament", both(&heuristics::GaOptions::tournament_size), "GA/EGA tournament size")
      ->default_str(std::to_string(o.ga.tournament_size));
  command
      .add_option_function<double>("--crossover-rate", both(&heuristics::GaOptions::crossover_rate),
                                   "GA/EGA PMX crossover probability")
      ->default_str(fmt::format("{}", o.ga.crossover_rate));
  command
      .add_option_function<double>("--mutation-rate", both(&heuristics::GaOptions::mutation_rate),
                                   "GA mutation probability; EGA: mu0")
      ->default_str(fmt::format("GA {}, EGA {}", o.ga.mutation_rate, o.ega.ga.mutation_rate));
  command.add_option("--alpha", o.ega.alpha, "EGA mutation decay: mu(g) = mu0 exp(-alpha g / G)")->capture_default_str();
  command.add_option("--elite", o.ega.elite_percent, "EGA elite share E, percent")->capture_default_str();
  command.add_option("--memetic-iterations", o.memetic.max_iterations, "memetic: offspring before it stops")
      ->check(positive_number)
      ->capture_default_str();
  command.add_option("--memetic-stall", o.memetic.max_iterations_no_improvement,
                     "memetic: offspring without improvement before it stops")
      ->check(positive_number)
      ->capture_default_str();
  command.add_option("--memetic-swap-star", o.memetic.swap_star,
                     "memetic: SWAP* between routes (true/false; never under the mission model, docs/heuristics.md)")
      ->capture_default_str();
  command.add_option("--memetic-islands", o.memetic.islands,
                     "memetic: populations searched in parallel, one thread each, exchanging their best every "
                     "--memetic-migration offspring (docs/heuristics.md, \"Islands\"); a seed gives the same plan "
                     "for the same number of islands")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command.add_option("--memetic-migration", o.memetic.migration_interval,
                     "memetic: offspring of each island between exchanges of the best solution")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000}))
      ->capture_default_str();
  command.add_option("--memetic-batch", o.memetic.offspring_batch,
                     "memetic: offspring drawn from the population at once and educated in parallel "
                     "(docs/heuristics.md, \"Offspring in batches\"); a seed gives the same plan for the same "
                     "batch, whatever the number of threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command.add_option("--memetic-threads", o.memetic.threads,
                     "memetic: threads that educate a batch (0: one per offspring of a batch, within the "
                     "machine's cores); changes the time, not the plan")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  command.add_option("--cmaes-sigma", o.cmaes.sigma0, "CMA-ES initial step in key space")->capture_default_str();
}

void add_smoothing_options(CLI::App& command, smoothing::PlanSmoothingOptions& options) {
  command.add_option("--smooth-spacing", options.smoothing.spacing_m, "smoothing: waypoint spacing, m")->capture_default_str();
  command.add_option("--accel", options.longitudinal_accel_mps2, "speed profile: longitudinal acceleration limit, m/s^2")
      ->check(positive_number)->capture_default_str();
  command.add_option("--lateral-accel", options.lateral_accel_mps2, "speed profile: lateral acceleration limit, m/s^2")
      ->check(positive_number)->capture_default_str();
  command.add_option("--air-turn-radius", options.air_min_turn_radius_m, "smoothing: turning radius limit for air vehicles, m")
      ->check(non_negative_number)->capture_default_str();
}

void add_smoothing_choice(CLI::App& command, pipeline::SolveOptions& options) {
  command
      .add_option_function<std::string>(
          "--smooth",
          [&options](const std::string& name) {
            options.smoothing = name == "none" ? pipeline::Smoothing::none : pipeline::Smoothing::ceres;
          },
          "ceres (smoothed paths with a speed profile) or none")
      ->check(CLI::IsMember({"ceres", "none"}))
      ->default_str("ceres");
  add_smoothing_options(command, options.smoothing_options);
}

}  // namespace rescueplan::app
