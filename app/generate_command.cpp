#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/output_files.h"
#include "app/seed_option.h"
#include "formulation/atomic_file.h"
#include "formulation/scenario_generator.h"
#include "formulation/scenario_io.h"

namespace rescueplan::app {

void add_generate_command(CLI::App& app, Action& run) {
  auto options = std::make_shared<GeneratorOptions>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("generate", "draw a random scenario of the paper's setup (docs/scenarios.md)");
  cmd->add_option("--tasks", options->tasks, "number of tasks")->capture_default_str();
  cmd->add_option("--uavs", options->uavs, "number of UAVs (60 km/h, 15 km, 5 kg)")->capture_default_str();
  cmd->add_option("--ugvs", options->ugvs, "number of UGVs (30 km/h, 25 km, 50 kg)")->capture_default_str();
  cmd->add_option("--obstacles", options->obstacles, "number of circular obstacles")->capture_default_str();
  add_seed_option(*cmd, options->seed);
  cmd->add_option("--ugv-turn-radius", options->ugv_min_turn_radius_m, "UGV min_turn_radius, m (0: none)")
      ->capture_default_str();
  cmd->add_flag("--mission", options->mission,
               "medical mission fields: triage priorities 9/3/1, deadlines for the critical tasks and half the "
               "serious ones (2.5-5 x the fastest direct trip), sorties 4 (UAV) / 3 (UGV), turnaround 300 s / 600 s");
  cmd->add_option("--uav-sorties", options->uav_sorties, "with --mission: sorties per UAV")->capture_default_str();
  cmd->add_option("--ugv-sorties", options->ugv_sorties, "with --mission: sorties per UGV")->capture_default_str();
  cmd->add_option("--name", options->name, "scenario name (default generated-<tasks>-s<seed>)");
  cmd->add_option("--out", *out, "output file (default: standard output)");
  cmd->callback([&run, options, out] {
    run = [options, out] {
      check_outputs({}, {{"--out", *out}});
      const std::string json = scenario_to_json(generate_scenario(*options));
      if (out->empty())
        std::cout << json;
      else
        write_file_atomically(*out, json);
      return 0;
    };
  });
}

}  // namespace rescueplan::app
