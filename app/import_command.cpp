// `rescueplan import geojson|kml FILE --out SCENARIO`: a scenario from a GIS layer (docs/geographic.md).

#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/origin_option.h"
#include "app/output_files.h"
#include "formulation/atomic_file.h"
#include "formulation/scenario_io.h"
#include "interchange/fleet_file.h"
#include "interchange/geojson_import.h"
#include "interchange/kml_import.h"

namespace rescueplan::app {
namespace {

struct ImportArguments {
  std::string input;
  std::string out;
  std::string origin;
  std::string fleet;
  std::string name;
  std::optional<double> safety_distance_m;
};

void add_format(CLI::App& import, Action& run, const std::string& format, const std::string& description) {
  auto args = std::make_shared<ImportArguments>();
  CLI::App* cmd = import.add_subcommand(format, description);
  cmd->add_option("file", args->input, format + " file")->required();
  cmd->add_option("--out", args->out, "the scenario JSON to write (docs/formats.md)")->required();
  cmd->add_option("--origin", args->origin,
                  "LAT,LON (WGS84 degrees) of the local (0, 0); default: the bounds feature's origin, else the base");
  cmd->add_option("--fleet", args->fleet,
                  "JSON file with \"vehicle_types\" (a scenario serves); default: the bounds feature's, else the "
                  "generator's 10 UAVs and 5 UGVs");
  cmd->add_option("--safety-distance", args->safety_distance_m, "metres; default: the bounds feature's, else 0");
  cmd->add_option("--name", args->name, "scenario name; default: the bounds feature's, else the file's stem");
  cmd->callback([&run, args, format] {
    run = [args, format] {
      check_outputs({{"", args->input}, {"--fleet", args->fleet}}, {{"--out", args->out}});
      interchange::ImportOptions options;
      options.origin = parse_origin_option(args->origin);
      if (!args->fleet.empty()) options.fleet = interchange::read_fleet(args->fleet);
      options.safety_distance_m = args->safety_distance_m;
      options.name = args->name;
      const interchange::ImportedScenario imported = format == "geojson"
                                                         ? interchange::import_geojson(args->input, options)
                                                         : interchange::import_kml(args->input, options);
      for (const std::string& w : imported.warnings) std::cerr << "warning: " << w << "\n";
      write_file_atomically(args->out, scenario_to_json(imported.instance));
      return 0;
    };
  });
}

}  // namespace

void add_import_command(CLI::App& app, Action& run) {
  CLI::App* import = app.add_subcommand("import", "a scenario from a GIS layer: GeoJSON or KML (docs/geographic.md)");
  import->require_subcommand(1);
  add_format(*import, run, "geojson", "GeoJSON FeatureCollection (RFC 7946) -> scenario");
  add_format(*import, run, "kml", "KML 2.2 Placemarks with ExtendedData -> scenario");
}

}  // namespace rescueplan::app
