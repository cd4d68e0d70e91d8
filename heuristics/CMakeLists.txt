# rescueplan::heuristics: allocation (Random, K-Means, GA, EGA) and sequencing (CMA-ES over random keys).
add_library(rescueplan_heuristics STATIC
  cmaes.cpp
)
add_library(rescueplan::heuristics ALIAS rescueplan_heuristics)
target_include_directories(rescueplan_heuristics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_heuristics
  PUBLIC rescueplan::formulation Eigen3::Eigen
  PRIVATE fmt::fmt)
rescueplan_warnings(rescueplan_heuristics)
