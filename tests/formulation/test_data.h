#pragma once
// Where the fixtures live: tests/data in this repository, and the shared benchmark folder beside it.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "formulation/instance.h"
#include "formulation/scenario_io.h"
#include "formulation/travel_matrices.h"

namespace rescueplan::testing {

inline std::filesystem::path test_data(const std::string& relative) {
  return std::filesystem::path(RESCUEPLAN_TEST_DATA_DIR) / relative;
}

inline std::filesystem::path shared_benchmark(const std::string& relative) {
  return std::filesystem::path(RESCUEPLAN_SHARED_DIR) / "benchmarks" / relative;
}

inline std::filesystem::path scenario_fixture(const std::string& name) {
  return test_data("scenarios/" + name + ".json");
}

// False while travel_matrices(geodesic) refuses scenarios with obstacles (std::logic_error: the geometry
// module is not linked yet). Tests that need geodesics skip on it, and run as soon as geodesics exist.
inline bool geodesics_available() {
  const Instance with_obstacles = read_scenario(scenario_fixture("Valid"));
  try {
    travel_matrices(with_obstacles, DistanceModel::geodesic);
    return true;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::logic_error&) {
    return false;
  }
}

inline constexpr const char* no_geodesics_reason =
    "travel_matrices(geodesic) throws std::logic_error for scenarios with obstacles until the geometry module "
    "lands";

}  // namespace rescueplan::testing
