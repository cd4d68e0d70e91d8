#include "app/scenario_input.h"

#include "formulation/load_instance.h"

namespace rescueplan::app {

void ScenarioInput::add_to(CLI::App& command) {
  command.add_option("scenario", path, "scenario JSON, or a CVRPLIB .vrp / TSPLIB .tsp file")->required();
  // The same fleet limit as a scenario's counts, refused before the file is even read.
  command.add_option("--vehicles", vehicles, "benchmark files: vehicle count (default: the file's own, else 1)")
      ->check(CLI::Range(0, max_fleet_size));
  command.add_option("--distance", distance, "benchmark EUC_2D files: real or rounded (GEO, EXPLICIT use their own)")
      ->check(CLI::IsMember({"real", "rounded"}));
}

Instance ScenarioInput::load() const {
  BenchmarkOptions options;
  options.vehicles = vehicles;
  options.euclidean = distance == "real" ? EuclideanRule::real : EuclideanRule::rounded;
  return load_instance(path, options);
}

}  // namespace rescueplan::app
