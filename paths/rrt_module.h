#pragma once

// The entry point of rescueplan-rrt.so (core/solver_module.h).

#include "paths/informed_rrt_star.h"

namespace rescueplan::paths {

inline constexpr const char* kRrtModuleName = "rrt";
inline constexpr const char* kRrtModuleNeeds = "OMPL, for Informed-RRT* paths";

struct RrtModule {
  decltype(&paths::informed_rrt_star) informed_rrt_star;
};

}  // namespace rescueplan::paths
