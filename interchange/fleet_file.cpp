#include "interchange/fleet_file.h"

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"
#include "formulation/json_document.h"
#include "formulation/scenario_io.h"
#include "formulation/scenario_objects.h"

namespace rescueplan::interchange {

std::vector<VehicleType> parse_fleet(const nlohmann::json& vehicle_types, const std::string& source) {
  // Read through the scenario reader itself, in a scenario that holds nothing else, so that a fleet obeys
  // exactly the rules (and gets exactly the messages) of docs/formats.md.
  const nlohmann::json scenario = {{"bounds", {{-1, -1}, {1, 1}}}, {"base", {0, 0}}, {"tasks", nlohmann::json::array()},
                                   {"vehicle_types", vehicle_types}};
  return parse_scenario(scenario.dump(), source).vehicle_types();
}

std::vector<VehicleType> read_fleet(const std::filesystem::path& path) {
  const nlohmann::json root = json_fields::parse_document(read_file(path), path.string());
  if (!root.is_object() || !root.contains("vehicle_types"))
    throw InputError(path.string() + ": vehicle_types: required field is missing (a fleet file is "
                     "{\"vehicle_types\": [...]}, as in a scenario)");
  return parse_fleet(root["vehicle_types"], path.string());
}

nlohmann::ordered_json fleet_to_json(const std::vector<VehicleType>& fleet) {
  nlohmann::ordered_json types = nlohmann::ordered_json::array();
  for (const VehicleType& v : fleet) types.push_back(json_fields::vehicle_type_json(v));
  return types;
}

std::vector<VehicleType> default_fleet() {
  // The values of formulation/scenario_generator.cpp; tests/interchange compares the two.
  return {{"uav", VehicleKind::air, 10, 60.0 / 3.6, 15000.0, 5.0, 1.0, 0.0},
          {"ugv", VehicleKind::ground, 5, 30.0 / 3.6, 25000.0, 50.0, 1.0, 0.0}};
}

}  // namespace rescueplan::interchange
