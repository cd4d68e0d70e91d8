# rescueplan::paths: the paths stage, the polyline of every leg between consecutive stops: exact geodesics
# (geodesic_legs.h, the default) or OMPL Informed-RRT* (rrt_legs.h; OMPL kept private: no OMPL type in any
# public header). Both implement formulation's LegPaths, which the plan builder asks.
add_library(rescueplan_paths STATIC
  geodesic_legs.cpp
  rrt_legs.cpp
)
add_library(rescueplan::paths ALIAS rescueplan_paths)
target_include_directories(rescueplan_paths PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_paths
  PUBLIC rescueplan::formulation
  PRIVATE fmt::fmt rescueplan::ompl)
rescueplan_warnings(rescueplan_paths)
