# rescueplan::smoothing: waypoint smoothing with Ceres (penalties), an Ipopt cross-check (hard constraints),
# exact clearance and curvature checks, and a speed profile. Ceres and Ipopt stay behind the public headers.
add_library(rescueplan_smoothing STATIC
  ipopt_cross_check.cpp
  plan_smoothing.cpp
  smoother.cpp
  speed_profile.cpp
  turn_loops.cpp
  waypoint_problem.cpp
)
add_library(rescueplan::smoothing ALIAS rescueplan_smoothing)
target_include_directories(rescueplan_smoothing PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_smoothing PUBLIC rescueplan::geometry rescueplan::formulation PRIVATE fmt::fmt Ceres::ceres PkgConfig::IPOPT TBB::tbb)
rescueplan_warnings(rescueplan_smoothing)
