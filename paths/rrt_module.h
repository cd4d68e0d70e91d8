#pragma once

// The entry point of rescueplan-rrt.so (core/solver_module.h).

#include "paths/informed_rrt_star.h"

namespace rescueplan::paths {

struct RrtModule {
  static constexpr const char* name = "rrt";
  static constexpr const char* needs = "OMPL, for Informed-RRT* paths";
  decltype(&paths::informed_rrt_star) informed_rrt_star;
};

}  // namespace rescueplan::paths
