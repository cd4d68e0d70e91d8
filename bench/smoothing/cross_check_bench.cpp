// The Ipopt cross-check on every route of a plan whose vehicle has a turning radius, with the exact Hessian
// and with Ipopt's limited-memory quasi-Newton one. One line per route: seconds, iterations, status and the
// agreement with Ceres. See docs/BENCHMARKS.md.
//
//   cross_check_bench SCENARIO PLAN [exact|limited-memory|both]

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <iostream>
#include <string>

#include "formulation/plan_io.h"
#include "formulation/scenario_io.h"
#include "smoothing/ipopt_cross_check.h"
#include "smoothing/plan_smoothing.h"

int main(int argc, char** argv) {
  using namespace rescueplan;
  if (argc < 3) {
    std::cerr << "usage: cross_check_bench SCENARIO PLAN [exact|limited-memory|both]\n";
    return 2;
  }
  try {
    const Instance instance = read_scenario(argv[1]);
    const Plan plan = read_plan(argv[2]);
    const std::string mode = argc > 3 ? argv[3] : "both";
    const smoothing::PlanSmoothingOptions options;
    std::cout << "route,hessian,waypoints,constraints,ceres_s,ipopt_s,iterations,status,max_difference_m,"
                 "relative_objective_difference,ceres_violation_m,ipopt_violation_m\n";
    for (const Route& route : plan.routes) {
      if (route.tasks.empty()) continue;
      const smoothing::SmoothingInput input = smoothing::smoothing_input(instance, route, options);
      if (!(input.min_turn_radius_m > 0.0)) continue;
      for (const bool exact : {true, false}) {
        if ((exact && mode == "limited-memory") || (!exact && mode == "exact")) continue;
        smoothing::CrossCheckOptions check;
        check.exact_hessian = exact;
        const smoothing::CrossCheckResult r = smoothing::cross_check_with_ipopt(input, options.smoothing, check);
        std::cout << fmt::format("{},{},{},{},{:.3f},{:.3f},{},{},{:.3g},{:.3g},{:.3g},{:.3g}\n", route.vehicle,
                                 exact ? "exact" : "limited-memory", r.ceres_waypoints.size(), r.constraints,
                                 r.ceres_time_s, r.ipopt_time_s, r.ipopt_iterations, r.ipopt_status,
                                 r.max_waypoint_difference_m,
                                 std::abs(r.ipopt_objective - r.ceres_objective) / std::abs(r.ceres_objective),
                                 r.ceres_max_constraint_violation_m, r.ipopt_max_constraint_violation_m)
                  << std::flush;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "cross_check_bench: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
