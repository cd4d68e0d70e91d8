// The executable's Informed-RRT*: loads rescueplan-rrt.so on first use (core/solver_module.h).
#include "core/solver_module.h"
#include "paths/rrt_module.h"

namespace rescueplan::paths {

geometry::Polyline informed_rrt_star(const geometry::ObstacleField& field, const geometry::Box& box, geometry::Point a,
                                     geometry::Point b, const RrtOptions& options, LegReport& report) {
  return solver_module::table<RrtModule>().informed_rrt_star(field, box, a, b, options, report);
}

}  // namespace rescueplan::paths
