// `rescueplan bench mission`: every method on generated medical mission scenarios (generate --mission) over
// many seeds, under the latency objective, with the best valid lower bound beside them: the paper's Table 1
// for the mission model (weighted latency, makespan, late tasks).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>

#include "app/commands.h"
#include "app/output_files.h"
#include "app/sample_stats.h"
#include "app/solve_options_cli.h"
#include "formulation/atomic_file.h"
#include "formulation/exact/lower_bounds.h"
#include "formulation/scenario_generator.h"
#include "pipeline/methods.h"

namespace rescueplan::app {
namespace {

struct MissionSetting {
  int tasks, uavs, ugvs;
  std::string label() const { return fmt::format("{} tasks ({} UAV + {} UGV)", tasks, uavs, ugvs); }
};

// The committed scenarios' fleets (data/scenarios/mission-*.json): tight enough that vehicles fly
// several sorties.
MissionSetting fleet_for(int tasks) {
  if (tasks <= 15) return {tasks, 3, 2};
  if (tasks <= 30) return {tasks, 5, 3};
  return {tasks, 8, 4};
}

struct MissionRun {
  std::string setting, method;
  std::uint64_t seed = 0;
  double latency_s = NAN, makespan_s = NAN, runtime_s = 0;
  int late = 0;
  bool feasible = false;
};

struct MissionBenchOptions {
  std::string out;
  int seeds = 10;
  std::string settings = "15,30,60";
  pipeline::SolveOptions choice;
};

std::string cell(const SampleStats& s, double scale) {
  if (s.n == 0) return s.infeasible ? fmt::format("none ({} infeasible)", s.infeasible) : "n/a";
  return fmt::format("{:.1f} ± {:.1f}{}", s.mean * scale, s.sd * scale,
                     s.infeasible ? fmt::format(" ({} infeasible)", s.infeasible) : "");
}

std::vector<MissionSetting> parse_settings(const std::string& text) {
  std::vector<MissionSetting> settings;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    int n = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), n);
    if (error != std::errc() || end != item.data() + item.size() || n < 1 || n > 1000)
      throw std::invalid_argument(fmt::format("--settings: \"{}\" is not a task count from 1 to 1000", item.substr(0, 20)));
    settings.push_back(fleet_for(n));
    at = comma + 1;
  }
  return settings;
}

int run_mission_bench(const MissionBenchOptions& o) {
  namespace fs = std::filesystem;
  const std::vector<MissionSetting> settings = parse_settings(o.settings);
  fs::create_directories(o.out);
  using pipeline::Allocation;
  const std::vector<Allocation> methods{Allocation::constructive, Allocation::random, Allocation::kmeans,
                                        Allocation::ga,           Allocation::ega,    Allocation::memetic};
  std::vector<MissionRun> runs;
  std::map<std::string, std::map<std::string, int>> bound_names;
  for (const MissionSetting& setting : settings) {
    for (int k = 1; k <= o.seeds; ++k) {
      const auto seed = static_cast<std::uint64_t>(k);
      GeneratorOptions g;
      g.tasks = setting.tasks;
      g.uavs = setting.uavs;
      g.ugvs = setting.ugvs;
      g.seed = seed;
      g.mission = true;
      const Instance instance = generate_scenario(g);
      const TravelMatrices geodesic = travel_matrices(instance, DistanceModel::geodesic);
      for (const Allocation a : methods) {
        pipeline::SolveOptions c = o.choice;
        c.allocation = a;
        c.objective = Objective::latency;
        c.seed = seed;
        const pipeline::MethodRun run = pipeline::run_method(instance, geodesic, c);
        const AssignmentCost cost = assignment_cost(instance, geodesic, run.result.assignment);
        runs.push_back({setting.label(), std::string(pipeline::name_of(a)) +
                                             (pipeline::sequencing_of(c) == pipeline::Sequencing::cmaes ? "+cmaes" : ""),
                        seed, cost.weighted_latency_s, cost.makespan_s, run.result.runtime_s, cost.late_tasks,
                        cost.feasible});
      }
      exact::LowerBoundOptions lb;
      lb.objective = Objective::latency;
      // The column-generation bound over vehicle schedules: on these fleets it is the one that certifies
      // (docs/BENCHMARKS.md, "Column generation"); the others sit 30-50 % below the plans.
      lb.column_generation_time_limit_s = 20.0;
      const exact::LowerBoundReport bound = exact::lower_bounds(instance, geodesic, lb);
      runs.push_back({setting.label(), "best lower bound", seed, bound.best.value, NAN, 0, 0, true});
      ++bound_names[setting.label()][bound.best.name];
      std::cerr << fmt::format("bench mission: {} seed {} done\n", setting.label(), seed);
    }
  }

  std::string csv = "setting,seed,method,weighted_latency_s,makespan_s,late_tasks,feasible,runtime_s\n";
  for (const MissionRun& r : runs)
    csv += fmt::format("\"{}\",{},{},{},{},{},{},{:.4f}\n", r.setting, r.seed, r.method, r.latency_s, r.makespan_s,
                       r.late, r.feasible ? 1 : 0, r.runtime_s);
  write_file_atomically(fs::path(o.out) / "runs.csv", csv);

  std::vector<std::string> names;
  for (const MissionRun& r : runs)
    if (std::find(names.begin(), names.end(), r.method) == names.end()) names.push_back(r.method);
  auto table = [&](const std::string& title, double MissionRun::*field, double scale) {
    std::string md = title;
    md += "\n\n| method |";
    for (const MissionSetting& s : settings) {
      md += " ";
      md += s.label();
      md += " |";
    }
    md += "\n|---|";
    for (std::size_t i = 0; i < settings.size(); ++i) md += "---:|";
    md += "\n";
    for (const std::string& m : names) {
      if (field == &MissionRun::makespan_s && m == "best lower bound") continue;
      md += "| ";
      md += m;
      md += " |";
      for (const MissionSetting& s : settings) {
        md += " ";
        md += cell(method_stats(runs, s.label(), m, field), scale);
        md += " |";
      }
      md += "\n";
    }
    return md + "\n";
  };
  std::string md = table(fmt::format("Weighted latency (min: sum of priority x arrival), objective latency, mean ± sd "
                                     "over {} seeds (feasible runs; infeasible ones counted):", o.seeds),
                         &MissionRun::latency_s, 1.0 / 60.0);
  md += table("Makespan (min) of the same plans:", &MissionRun::makespan_s, 1.0 / 60.0);
  md += "Late tasks: a feasible plan has none; a method whose plan breaks a deadline reports it infeasible (counted above).\n";
  md += "\nBest lower bound on the weighted latency (formulation/exact/lower_bounds.h):";
  for (const MissionSetting& s : settings) {
    std::string which;
    for (const auto& [name, count] : bound_names[s.label()]) which += fmt::format("{}{} on {}", which.empty() ? "" : ", ", name, count);
    md += fmt::format(" {}: {}.", s.label(), which);
  }
  md += "\n";
  write_file_atomically(fs::path(o.out) / "summary.md", md);
  std::cout << md << "\nwritten: runs.csv and summary.md in " << o.out << "\n";
  return 0;
}

}  // namespace

void add_bench_mission_command(CLI::App& bench, Action& run) {
  auto o = std::make_shared<MissionBenchOptions>();
  CLI::App* mission =
      bench.add_subcommand("mission", "every method on generated mission scenarios (latency objective) over many seeds");
  mission->add_option("--out", o->out, "folder for runs.csv and summary.md")->required();
  mission->add_option("--seeds", o->seeds, "scenarios (and method seeds) 1..N per setting")->check(CLI::Range(1, 1000))->capture_default_str();
  mission->add_option("--settings", o->settings,
                      "task counts, comma-separated (up to 15: 3 UAV + 2 UGV, up to 30: 5 + 3, else 8 + 4)")
      ->capture_default_str();
  add_method_options(*mission, o->choice);
  mission->callback([&run, o] {
    run = [o] {
      check_outputs({}, {{"--out", o->out, OutputKind::folder}});
      return run_mission_bench(*o);
    };
  });
}

}  // namespace rescueplan::app
