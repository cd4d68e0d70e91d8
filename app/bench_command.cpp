// `rescueplan bench paper`: the paper's experiments (Table 1, Figs. 3-5) over many seeds, with the exact
// optimum or a valid lower bound beside every heuristic.

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>

#include "app/charts.h"
#include "app/commands.h"
#include "app/output_files.h"
#include "app/sample_stats.h"
#include "app/solve_options_cli.h"
#include "app/plan_picture.h"
#include "formulation/plan_builder.h"
#include "formulation/route_cost.h"
#include "formulation/atomic_file.h"
#include "formulation/geometry_profiles.h"
#include "formulation/exact/exact_dp.h"
#include "formulation/exact/lower_bounds.h"
#include "formulation/scenario_generator.h"
#include "paths/geodesic_legs.h"
#include "pipeline/methods.h"

namespace rescueplan::app {
namespace {

struct Setting {
  int tasks, uavs, ugvs;
  std::string label() const { return fmt::format("{} tasks ({} UAV + {} UGV)", tasks, uavs, ugvs); }
};

struct Run {
  std::string setting, method;
  std::uint64_t seed = 0;
  double makespan_s = NAN, distance_m = NAN, runtime_s = 0;
  bool feasible = false;
};

struct BenchOptions {
  std::string out;
  int seeds = 10;
  std::string settings = "15,30,60";
  pipeline::SolveOptions choice;  // GA/EGA/CMA-ES options and the distances the allocation sees
};

Run measure(const Instance& instance, const TravelMatrices& geodesic, const std::string& setting, std::uint64_t seed,
            const std::string& method, const SolveResult& result) {
  const AssignmentCost cost = assignment_cost(instance, geodesic, result.assignment);
  return {setting, method, seed, cost.makespan_s, cost.total_distance_m, result.runtime_s, cost.feasible};
}

std::string mean_sd(const SampleStats& s, double scale, int digits) {
  if (s.n == 0) return "n/a";
  return fmt::format("{:.{}f} ± {:.{}f}", s.mean * scale, digits, s.sd * scale, digits);
}

// The paper's Fig. 6: one vehicle's route before and after CMA-ES: the vehicle whose route it shortened most,
// else (the GA's orders are often already optimal) the vehicle with the most tasks.
void draw_sequencing_figure(const Instance& instance, const TravelMatrices& geodesic, const SolveResult& before,
                            const SolveResult& after, const std::filesystem::path& out) {
  std::size_t best = 0;
  double gain = 0;
  for (std::size_t v = 0; v < before.assignment.routes.size(); ++v) {
    const DistanceMatrix& m = geodesic.of(instance.vehicle_types()[instance.vehicles()[v].type].kind);
    const double g = route_length(m, before.assignment.routes[v]) - route_length(m, after.assignment.routes[v]);
    const bool more_tasks = before.assignment.routes[v].size() > before.assignment.routes[best].size();
    if (g > gain || (gain == 0 && g == 0 && more_tasks)) {
      gain = std::max(g, 0.0);
      best = v;
    }
  }
  const auto legs = paths::geodesic_legs(instance);
  for (const auto& [result, name] : {std::pair{&before, "before"}, std::pair{&after, "after"}}) {
    SolveResult one = *result;
    for (std::size_t v = 0; v < one.assignment.routes.size(); ++v)
      if (v != best) one.assignment.routes[v].clear();
    Plan plan = build_plan(instance, one, *legs);
    plan.scenario = fmt::format("{}: {} CMA-ES{}", instance.vehicles()[best].name, name, gain > 0 ? "" : " (no change)");
    draw_plan(instance, plan, out / fmt::format("fig6-sequencing-{}.png", name));
  }
}

int run_bench(const BenchOptions& o) {
  namespace fs = std::filesystem;
  std::vector<Setting> settings;
  for (std::size_t at = 0; at < o.settings.size();) {
    const std::size_t comma = std::min(o.settings.find(',', at), o.settings.size());
    const std::string item = o.settings.substr(at, comma - at);
    int n = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), n);
    if (error != std::errc() || end != item.data() + item.size() || n < 1 || static_cast<std::size_t>(n) > max_tasks)
      throw std::invalid_argument(fmt::format("--settings: \"{}\" is not a task count from 1 to {}", item.substr(0, 20), max_tasks));
    settings.push_back(n >= 60 ? Setting{n, 20, 10} : Setting{n, 10, 5});  // the paper's fleets
    at = comma + 1;
  }
  fs::create_directories(o.out);

  using pipeline::Allocation;
  const std::vector<Allocation> allocations{Allocation::random, Allocation::kmeans, Allocation::ga, Allocation::ega};
  std::vector<Run> runs;
  std::map<std::string, std::vector<double>> convergence_sum;  // per setting, EGA best fitness per generation
  std::map<std::string, std::map<std::string, int>> bound_names;  // per setting, which bound was best how often
  for (const Setting& setting : settings) {
    const std::string label = setting.label();
    std::vector<double>& curve = convergence_sum[label];
    for (int k = 1; k <= o.seeds; ++k) {
      const auto seed = static_cast<std::uint64_t>(k);
      GeneratorOptions g;
      g.tasks = setting.tasks;
      g.uavs = setting.uavs;
      g.ugvs = setting.ugvs;
      g.seed = seed;
      const Instance instance = generate_scenario(g);
      const GeometryProfiles profiles(instance);
      const TravelMatrices geodesic = travel_matrices(instance, profiles, DistanceModel::geodesic);
      const TravelMatrices seen = travel_matrices(instance, profiles, o.choice.distances);

      for (const Allocation allocation : allocations) {
        const std::string a = pipeline::name_of(allocation);
        // The paper's pipeline: allocation by total distance (Eq. 5), then CMA-ES; each measured before and
        // after sequencing, by the exact geodesic distances.
        pipeline::SolveOptions c = o.choice;
        c.allocation = allocation;
        c.objective = Objective::distance;
        c.seed = seed;
        c.sequencing = pipeline::Sequencing::none;
        const pipeline::MethodRun before = pipeline::run_method(instance, seen, c);
        runs.push_back(measure(instance, geodesic, label, seed, a, before.result));
        c.sequencing = pipeline::Sequencing::cmaes;
        const pipeline::MethodRun after = pipeline::run_method(instance, seen, c);
        runs.push_back(measure(instance, geodesic, label, seed, a + "+cmaes", after.result));
        if (allocation == Allocation::ega && k == 1 && &setting == &settings.front())
          draw_sequencing_figure(instance, geodesic, before.result, after.result, o.out);
        if (allocation == Allocation::ega) {
          if (curve.size() < before.convergence.size()) curve.resize(before.convergence.size(), 0.0);
          for (std::size_t i = 0; i < before.convergence.size(); ++i) curve[i] += before.convergence[i] / o.seeds;
        }
      }
      pipeline::SolveOptions m = o.choice;
      m.seed = seed;
      m.allocation = Allocation::ega;
      m.objective = Objective::makespan;
      runs.push_back(measure(instance, geodesic, label, seed, "ega-makespan+cmaes", pipeline::run_method(instance, seen, m).result));
      m.allocation = Allocation::memetic;
      m.sequencing = pipeline::Sequencing::none;
      runs.push_back(measure(instance, geodesic, label, seed, "memetic", pipeline::run_method(instance, geodesic, m).result));

      if (instance.num_tasks() <= 16) {
        exact::ExactDpOptions e;
        runs.push_back(measure(instance, geodesic, label, seed, "exact (makespan optimum)", exact::solve_exact_dp(instance, geodesic, e)));
      }
      exact::LowerBoundOptions lb;
      const exact::LowerBoundReport bound = exact::lower_bounds(instance, geodesic, lb);
      runs.push_back({label, "best lower bound", seed, bound.best.value, NAN, 0, true});
      ++bound_names[label][bound.best.name];
      std::cerr << fmt::format("bench paper: {} seed {} done\n", label, seed);
    }
  }

  // Every run, for anyone who wants other statistics.
  std::string csv = "setting,seed,method,makespan_s,total_distance_m,feasible,runtime_s\n";
  for (const Run& r : runs)
    csv += fmt::format("\"{}\",{},{},{},{},{},{:.4f}\n", r.setting, r.seed, r.method, r.makespan_s, r.distance_m,
                       r.feasible ? 1 : 0, r.runtime_s);
  write_file_atomically(fs::path(o.out) / "runs.csv", csv);

  std::vector<std::string> methods;
  for (const Run& r : runs)
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);

  std::string md = fmt::format("Makespan (min), mean ± sd over {} seeds (feasible runs only; infeasible runs counted):\n\n", o.seeds);
  md += "| method |";
  for (const Setting& s : settings) md += " " + s.label() + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < settings.size(); ++i) md += "---:|";
  md += "\n";
  std::string table = "setting,method,makespan_min_mean,makespan_min_sd,distance_km_mean,distance_km_sd,feasible,infeasible\n";
  for (const std::string& m : methods) {
    md += "| " + m + " |";
    for (const Setting& s : settings) {
      const SampleStats ms = method_stats(runs, s.label(), m, &Run::makespan_s);
      const SampleStats ds = method_stats(runs, s.label(), m, &Run::distance_m);
      md += " " + mean_sd(ms, 1.0 / 60.0, 1) + (ms.infeasible ? fmt::format(" ({} infeasible)", ms.infeasible) : "") + " |";
      table += fmt::format("\"{}\",{},{},{},{},{},{},{}\n", s.label(), m, ms.mean / 60, ms.sd / 60, ds.mean / 1000,
                           ds.sd / 1000, ms.n, ms.infeasible);
    }
    md += "\n";
  }
  // Which bound it was, and on how many seeds a heuristic meets it: there the heuristic is proven optimal.
  md += "\nBest lower bound (the largest valid one per seed, formulation/exact/lower_bounds.h):";
  for (const Setting& s : settings) {
    std::string names;
    for (const auto& [name, count] : bound_names[s.label()]) names += fmt::format("{}{} on {}", names.empty() ? "" : ", ", name, count);
    int met = 0;
    for (const Run& b : runs) {
      if (b.setting != s.label() || b.method != "best lower bound") continue;
      for (const Run& r : runs)
        if (r.setting == b.setting && r.seed == b.seed && r.method == "memetic" && r.feasible &&
            r.makespan_s <= b.makespan_s * (1 + 1e-9))
          ++met;
    }
    md += fmt::format(" {}: {}; memetic meets it (so is proven optimal) on {} of {} seeds.", s.label(), names, met, o.seeds);
  }
  md += "\n";
  md += "\nTotal path length (km), mean ± sd:\n\n| method |";
  for (const Setting& s : settings) md += " " + s.label() + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < settings.size(); ++i) md += "---:|";
  md += "\n";
  for (const std::string& m : methods) {
    if (m == "best lower bound") continue;
    md += "| " + m + " |";
    for (const Setting& s : settings) md += " " + mean_sd(method_stats(runs, s.label(), m, &Run::distance_m), 1e-3, 1) + " |";
    md += "\n";
  }
  write_file_atomically(fs::path(o.out) / "table1.csv", table);
  write_file_atomically(fs::path(o.out) / "summary.md", md);

  // Fig. 3: total path length by allocation strategy (after CMA-ES, as the paper's pipeline).
  std::vector<BarGroup> fig3, fig5;
  for (const Setting& s : settings) {
    BarGroup g3{s.label(), {}, {}}, g5{s.label(), {}, {}};
    for (const Allocation a : allocations) {
      const SampleStats st = method_stats(runs, s.label(), std::string(pipeline::name_of(a)) + "+cmaes", &Run::distance_m);
      g3.values.push_back(st.mean / 1000);
      g3.errors.push_back(st.sd / 1000);
    }
    for (const std::string& m : {std::string("ega"), std::string("ega+cmaes")}) {
      const SampleStats st = method_stats(runs, s.label(), m, &Run::distance_m);
      g5.values.push_back(st.mean / 1000);
      g5.errors.push_back(st.sd / 1000);
    }
    fig3.push_back(g3);
    fig5.push_back(g5);
  }
  bar_chart(fs::path(o.out) / "fig3-path-length-by-strategy.png", "Total path length by allocation (after CMA-ES)",
            "total path length (km)", {"Random", "K-Means", "GA", "EGA"}, fig3);
  bar_chart(fs::path(o.out) / "fig5-cmaes-before-after.png", "EGA total path length before and after CMA-ES",
            "total path length (km)", {"EGA", "EGA + CMA-ES"}, fig5);
  std::vector<LineSeries> fig4;
  for (const Setting& s : settings) {
    LineSeries line;
    line.label = s.label();
    for (double v : convergence_sum[s.label()]) line.y.push_back(v / 1000);
    fig4.push_back(line);
  }
  line_chart(fs::path(o.out) / "fig4-ega-convergence.png", "EGA convergence (mean best fitness over seeds)",
             "generation", "best fitness: total distance + penalties (km)", fig4);
  std::cout << md;
  std::cout << "\nwritten: runs.csv, table1.csv, summary.md and figures 3-6 in " << o.out << "\n";
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, Action& run) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* bench = app.add_subcommand("bench", "reproducible experiments");
  bench->require_subcommand(1);
  CLI::App* paper = bench->add_subcommand("paper", "the paper's Table 1 and Figs. 3-5 over many seeds");
  paper->add_option("--out", o->out, "folder for CSV, figures and summary.md")->required();
  paper->add_option("--seeds", o->seeds, "scenarios (and method seeds) 1..N per setting")->check(CLI::Range(1, 1000))->capture_default_str();
  paper->add_option("--settings", o->settings, "task counts, comma-separated (60+ get 20 UAV + 10 UGV, else 10 + 5)")
      ->capture_default_str();
  add_method_options(*paper, o->choice);
  paper->callback([&run, o] { run = [o] { check_outputs({}, {{"--out", o->out, OutputKind::folder}}); return run_bench(*o); }; });
  add_bench_mission_command(*bench, run);
  add_bench_replan_command(*bench, run);
}

}  // namespace rescueplan::app
