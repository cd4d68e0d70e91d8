#pragma once
// The fleet an imported scenario gets: from a JSON file (`--fleet`), from a list already in memory, or the
// scenario generator's.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "formulation/instance.h"

namespace rescueplan::interchange {

// Reads {"vehicle_types": [...]} (a whole scenario file serves too: only its vehicle types are read) with
// the scenario reader's rules (docs/formats.md). Throws InputError "<file>: vehicle_types[1].speed: ...".
std::vector<VehicleType> read_fleet(const std::filesystem::path& path);
// The same for a list of vehicle types already parsed; `source` names it in messages.
std::vector<VehicleType> parse_fleet(const nlohmann::json& vehicle_types, const std::string& source);
// The list as the scenario writer writes it.
nlohmann::ordered_json fleet_to_json(const std::vector<VehicleType>& fleet);

// The generator's fleet (docs/scenarios.md): 10 UAVs (60 km/h, 15 km, 5 kg), 5 UGVs (30 km/h, 25 km, 50 kg).
std::vector<VehicleType> default_fleet();

}  // namespace rescueplan::interchange
