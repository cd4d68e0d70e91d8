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

}  // namespace rescueplan::testing
