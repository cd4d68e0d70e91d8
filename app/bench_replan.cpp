// `rescueplan bench replan`: what replanning buys, over seeded event streams on one scenario (new tasks, a
// collapse across a route, a lost vehicle; replanning/event_streams.h): the replanned mission, the first plan
// flown without replanning, and the offline plan that knew every event at 0, with the replans' wall times.

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "app/commands.h"
#include "app/output_files.h"
#include "app/scenario_input.h"
#include "app/solve_options_cli.h"
#include "formulation/atomic_file.h"
#include "pipeline/solve.h"
#include "replanning/event_streams.h"
#include "replanning/simulate.h"
#include "validation/event_rules.h"

namespace rescueplan::app {
namespace {

struct ReplanBenchOptions {
  ScenarioInput input;
  int streams = 10;
  std::uint64_t seed = 1;
  std::string out;
  std::string events_dir;
  bool spare_supplies = false;
  pipeline::SolveOptions choice;
};

int run_replan_bench(const ReplanBenchOptions& o) {
  const Instance scenario = [&] {
    Instance loaded = o.input.load();
    if (!o.spare_supplies) return loaded;
    Instance::Data d = loaded.data();
    for (VehicleType& t : d.vehicle_types) t.spare_supplies = true;
    return Instance(std::move(d));
  }();
  const Plan first = pipeline::solve(scenario, o.choice).plan;
  std::string csv =
      "stream,events,valid,replanned_latency_s,replanned_failed,no_replanning_latency_s,no_replanning_failed,"
      "offline_latency_s,offline_failed,replanned_over_offline,no_replanning_over_offline,mean_replan_wall_s,"
      "max_replan_wall_s,violations,forced_delay_over_offline\n";
  double sum_ratio = 0.0, sum_ratio_none = 0.0, sum_forced = 0.0, sum_wall = 0.0, max_wall = 0.0;
  int valid = 0, late_only = 0, ratios = 0, replans = 0, failed_none = 0, failed_replanned = 0, picked_up = 0, handed_over = 0;
  std::cout << fmt::format("{}: {} event streams from seed {}\n", scenario.name(), o.streams, o.seed);
  std::cout << " stream  valid  replanned/offline  no-replan/offline  forced/offline  failed (replanned, no replanning, offline)  replan wall mean / max\n";
  for (int k = 0; k < o.streams; ++k) {
    Rng rng(o.seed + static_cast<std::uint64_t>(k));
    const MissionEvents events = replanning::random_event_stream(scenario, first, rng);
    if (!o.events_dir.empty()) {
      std::filesystem::create_directories(o.events_dir);
      write_file_atomically(std::filesystem::path(o.events_dir) / fmt::format("stream-{}.events.json", k + 1), events_to_json(events));
    }
    const replanning::Simulation sim = replanning::simulate(scenario, events, o.choice);
    const validation::ValidationReport report = validation::validate_with_events(scenario, events, sim.executed);
    const bool ok = report.valid();
    // The kinds of violation, once each: a mission only late is told apart from one no vehicle could fly.
    std::set<std::string> codes;
    for (const Violation& v : report.violations) codes.insert(v.code);
    const bool late = !ok && codes == std::set<std::string>{"deadline-missed"};
    valid += ok;
    late_only += late;
    double mean = 0.0, most = 0.0;
    for (const replanning::SimulationStep& s : sim.steps) {
      picked_up += static_cast<int>(s.picked_up.size());
      handed_over += static_cast<int>(s.handed_over.size());
      mean += s.wall_s / static_cast<double>(sim.steps.size());
      most = std::max(most, s.wall_s);
      sum_wall += s.wall_s;
      ++replans;
    }
    max_wall = std::max(max_wall, most);
    const double off = sim.offline.weighted_latency_s;
    const double ratio = off > 0.0 ? sim.flown.weighted_latency_s / off : 0.0;
    const double ratio_none = off > 0.0 ? sim.no_replanning.weighted_latency_s / off : 0.0;
    const double forced = off > 0.0 ? sim.forced_delay_s / off : 0.0;
    if (off > 0.0) sum_ratio += ratio, sum_ratio_none += ratio_none, sum_forced += forced, ++ratios;
    failed_none += sim.no_replanning.failed;
    failed_replanned += sim.flown.failed;
    std::cout << fmt::format(" {:6}  {:5}  {:17.3f}  {:17.3f}  {:14.3f}  {:3} {:3} {:3}{:37}{:.3f} / {:.3f} s\n", k + 1,
                             ok ? "yes" : late ? "late" : "NO", ratio, ratio_none, forced, sim.flown.failed,
                             sim.no_replanning.failed, sim.offline.failed, "", mean, most);
    csv += fmt::format("{},{},{},{:.3f},{},{:.3f},{},{:.3f},{},{:.5f},{:.5f},{:.6f},{:.6f},{},{:.5f}\n", k + 1, events.size(),
                       ok ? 1 : 0, sim.flown.weighted_latency_s, sim.flown.failed, sim.no_replanning.weighted_latency_s,
                       sim.no_replanning.failed, off, sim.offline.failed, ratio, ratio_none, mean, most,
                       fmt::join(codes, "+"), forced);
  }
  std::cout << fmt::format(
      "mean over {} streams: replanned latency {:.3f} x offline, no replanning {:.3f} x offline (over the tasks it "
      "served; it failed {} task(s) in all, replanning {}); of the replanned mission's excess, {:.3f} x offline is "
      "forced (tasks new or orphaned by a loss that no vehicle could reach sooner from where the fleet stood at that "
      "event); executed missions "
      "valid under their events: {} of {} ({} more only late, {} with other violations); {} replans, {:.3f} s mean, "
      "{:.3f} s max; {} task(s) served from spare supplies, {} handed over\n",
      ratios, ratios ? sum_ratio / ratios : 0.0, ratios ? sum_ratio_none / ratios : 0.0, failed_none, failed_replanned,
      ratios ? sum_forced / ratios : 0.0,
      valid, o.streams, late_only, o.streams - valid - late_only, replans, replans ? sum_wall / replans : 0.0, max_wall,
      picked_up, handed_over);
  if (!o.out.empty()) write_file_atomically(o.out, csv);
  return valid == o.streams ? 0 : 1;
}

}  // namespace

void add_bench_replan_command(CLI::App& bench, Action& run) {
  auto o = std::make_shared<ReplanBenchOptions>();
  CLI::App* cmd = bench.add_subcommand("replan", "replanned missions against no replanning and the offline plan, over seeded event streams");
  o->input.add_to(*cmd);
  cmd->add_option("--streams", o->streams, "event streams, seeded --stream-seed .. --stream-seed + N - 1")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--stream-seed", o->seed, "seed of the first stream")->capture_default_str();
  cmd->add_option("--out", o->out, "CSV, one row per stream");
  cmd->add_option("--events-dir", o->events_dir, "folder to write each stream's events file into (to rerun one with simulate)");
  cmd->add_flag("--spare-supplies", o->spare_supplies,
                "every vehicle type leaves the base with its whole payload (vehicle_types[].spare_supplies), as if the "
                "scenario said so: the same event streams, served also from what vehicles out carry spare");
  add_method_options(*cmd, o->choice);
  cmd->callback([&run, o] {
    run = [o] {
      check_outputs({{"", o->input.path}}, {{"--out", o->out}, {"--events-dir", o->events_dir, OutputKind::folder}});
      return run_replan_bench(*o);
    };
  });
}

}  // namespace rescueplan::app
