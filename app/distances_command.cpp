// `rescueplan distances`: the geodesic distance matrix of one vehicle kind (docs/formats.md, "Distance matrix").

#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/output_files.h"
#include "app/scenario_input.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::app {
namespace {

// Shortest round-trip decimal form, so that CSV and JSON carry the same numbers.
std::string number(double v) { return fmt::format("{}", v); }

void print_json(const DistanceMatrix& m, std::ostream& out) {
  out << "[\n";
  for (std::size_t i = 0; i < m.size(); ++i) {
    out << "  [";
    for (std::size_t j = 0; j < m.size(); ++j) out << (j ? ", " : "") << (m.reachable(i, j) ? number(m(i, j)) : "null");
    out << (i + 1 < m.size() ? "],\n" : "]\n");
  }
  out << "]\n";
}

void print_csv(const DistanceMatrix& m, std::ostream& out) {
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j = 0; j < m.size(); ++j) out << (j ? "," : "") << (m.reachable(i, j) ? number(m(i, j)) : "");
    out << "\n";
  }
}

}  // namespace

void add_distances_command(CLI::App& app, Action& run) {
  auto input = std::make_shared<ScenarioInput>();
  auto kind = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("json");
  CLI::App* cmd = app.add_subcommand("distances", "shortest collision-free distances among base and tasks");
  input->add_to(*cmd);
  cmd->add_option("--kind", *kind, "air or ground")->required()->check(CLI::IsMember({"air", "ground"}));
  cmd->add_option("--format", *format, "json or csv")->check(CLI::IsMember({"json", "csv"}));
  cmd->callback([&run, input, kind, format] {
    run = [input, kind, format] {
      check_outputs({{"", input->path}}, {});
      const Instance instance = input->load();
      const TravelMatrices travel = travel_matrices(instance, DistanceModel::geodesic);
      const DistanceMatrix& m = travel.of(*kind == "air" ? VehicleKind::air : VehicleKind::ground);
      if (*format == "csv")
        print_csv(m, std::cout);
      else
        print_json(m, std::cout);
      return 0;
    };
  });
}

}  // namespace rescueplan::app
