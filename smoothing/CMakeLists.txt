add_library(rescueplan_smoothing STATIC
  cross_check_report.cpp
  plan_smoothing.cpp
  smoother.cpp
  speed_profile.cpp
  turn_loops.cpp
  waypoint_problem.cpp
)
add_library(rescueplan::smoothing ALIAS rescueplan_smoothing)
target_include_directories(rescueplan_smoothing PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# Eigen for the Ceres headers of cost_terms.h, whose plain-double formulas waypoint_problem.cpp uses: headers
# only, the Ceres library is the ceres part's.
target_link_libraries(rescueplan_smoothing PUBLIC rescueplan::geometry rescueplan::formulation
                      PRIVATE fmt::fmt Eigen3::Eigen TBB::tbb)
rescueplan_warnings(rescueplan_smoothing)

# The solvers, each a solver part loaded by the executable when first used (cmake/SolverModules.cmake).
rescueplan_solver_part(ceres rescueplan_smoothing_ceres
  SOURCES ceres_solve.cpp
  MODULE_SOURCES ceres_module.cpp
  STUB_SOURCES ceres_module_stubs.cpp
  LIBRARIES Ceres::ceres
  DEPENDS rescueplan::geometry rescueplan::formulation
  CALLS rescueplan_smoothing)
rescueplan_use_solver_part(rescueplan_smoothing rescueplan_smoothing_ceres)

rescueplan_solver_part(ipopt rescueplan_smoothing_ipopt
  SOURCES ipopt_cross_check.cpp
  MODULE_SOURCES ipopt_module.cpp
  STUB_SOURCES ipopt_module_stubs.cpp
  LIBRARIES fmt::fmt Eigen3::Eigen PkgConfig::IPOPT
  DEPENDS rescueplan::geometry rescueplan::formulation
  CALLS rescueplan_smoothing)
rescueplan_use_solver_part(rescueplan_smoothing rescueplan_smoothing_ipopt)
