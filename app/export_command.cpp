// `rescueplan export SCENARIO PLAN --format geojson|kml|qgc|waypoints --out PATH`: a plan on a real map and
// as missions for ground control stations (docs/geographic.md).

#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/origin_option.h"
#include "app/output_files.h"
#include "formulation/atomic_file.h"
#include "formulation/input_error.h"
#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "interchange/atomic_folder.h"
#include "interchange/geojson_export.h"
#include "interchange/kml_export.h"
#include "interchange/mission_files.h"
#include "interchange/plan_geometry.h"

namespace rescueplan::app {
namespace {

struct ExportArguments {
  std::string scenario;
  std::string plan;
  std::string format;
  std::string out;
  std::string origin;
  interchange::MissionOptions mission;
};

// A plan made for another scenario would be drawn in the wrong place without a word: refuse it.
void require_plan_fits(const Instance& instance, const Plan& plan, const std::string& plan_path) {
  for (std::size_t r = 0; r < plan.routes.size(); ++r) {
    const Route& route = plan.routes[r];
    if (!instance.vehicle_index(route.vehicle))
      throw InputError(fmt::format("{}: routes[{}].vehicle: {} is not a vehicle of scenario {}", plan_path, r,
                                   quote_input(route.vehicle), quote_input(instance.name())));
    for (std::size_t k = 0; k < route.tasks.size(); ++k)
      if (!instance.task_index(route.tasks[k]))
        throw InputError(fmt::format("{}: routes[{}].tasks[{}]: {} is not a task of scenario {}", plan_path, r, k,
                                     quote_input(route.tasks[k]), quote_input(instance.name())));
  }
}

std::vector<interchange::FolderFile> folder_files(const std::vector<interchange::MissionFile>& files) {
  std::vector<interchange::FolderFile> out;
  for (const auto& f : files) out.push_back({f.name, f.content});
  return out;
}

}  // namespace

void add_export_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<ExportArguments>();
  CLI::App* cmd = app.add_subcommand(
      "export", "a plan as GeoJSON, KML, QGroundControl .plan or QGC WPL 110 missions (docs/geographic.md)");
  cmd->add_option("scenario", args->scenario, "scenario JSON (docs/formats.md)")->required();
  cmd->add_option("plan", args->plan, "plan JSON (docs/formats.md)")->required();
  cmd->add_option("--format", args->format,
                  "geojson or kml (one file); qgc or waypoints (a folder, one mission file per vehicle sortie)")
      ->required()
      ->check(CLI::IsMember({"geojson", "kml", "qgc", "waypoints"}));
  cmd->add_option("--out", args->out, "output file (geojson, kml) or folder (qgc, waypoints)")->required();
  cmd->add_option("--origin", args->origin, "LAT,LON (WGS84 degrees) of the local (0, 0) when the scenario has none");
  cmd->add_option("--altitude", args->mission.altitude_m, "qgc, waypoints: flight altitude above home, m (air vehicles)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10000.0));
  cmd->add_option("--tolerance", args->mission.tolerance_m,
                  "qgc, waypoints: how far waypoints may cut the planned path, m (clearance is always kept)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  cmd->callback([&run, args] {
    run = [args] {
      const bool folder = args->format == "qgc" || args->format == "waypoints";
      check_outputs({{"", args->scenario}, {"", args->plan}},
                    {{"--out", args->out, folder ? OutputKind::folder : OutputKind::file}});
      const std::optional<GeoOrigin> origin = parse_origin_option(args->origin);
      const Instance instance = read_scenario(args->scenario);
      const Plan plan = read_plan(args->plan);
      require_plan_fits(instance, plan, args->plan);
      const interchange::Georeference geo = interchange::export_georeference(instance, origin, args->scenario);
      for (const Route& r : plan.routes)
        if (!r.tasks.empty() && r.path.size() < 2)
          std::cerr << "warning: " << args->plan << ": " << r.vehicle << " has tasks but no path: its route is left out\n";
      if (args->format == "geojson") {
        write_file_atomically(args->out, interchange::geojson_export(instance, plan, geo));
      } else if (args->format == "kml") {
        write_file_atomically(args->out, interchange::kml_export(instance, plan, geo));
      } else {
        const auto missions = interchange::plan_missions(instance, plan, geo, args->mission);
        const auto files = args->format == "qgc" ? interchange::qgc_plan_files(missions)
                                                 : interchange::waypoint_files(missions);
        interchange::write_folder_atomically(args->out, folder_files(files));
        std::cerr << files.size() << " mission file(s) in " << args->out << "\n";
      }
      return 0;
    };
  });
}

}  // namespace rescueplan::app
