#pragma once
// The scenario argument that every command takes: a JSON scenario, or a CVRPLIB/TSPLIB file with
// --vehicles and --distance.

#include <string>

#include <CLI/CLI.hpp>

#include "formulation/instance.h"

namespace rescueplan::app {

struct ScenarioInput {
  std::string path;
  int vehicles = 0;
  std::string distance = "rounded";

  void add_to(CLI::App& command);
  Instance load() const;  // throws InputError
};

}  // namespace rescueplan::app
