#pragma once
// Where the fixtures live: tests/data in this repository (the test suite reads nothing outside it).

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

// A public CVRPLIB/TSPLIB file copied into tests/data/benchmarks ("cvrp/A-n32-k5.vrp").
inline std::filesystem::path benchmark_file(const std::string& relative) {
  return test_data("benchmarks/" + relative);
}

inline std::filesystem::path scenario_fixture(const std::string& name) {
  return test_data("scenarios/" + name + ".json");
}

}  // namespace rescueplan::testing
