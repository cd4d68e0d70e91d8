# rescueplan::pipeline: one planning run from scenario to validated plan (solve.h), the method registry
# (methods.h), the certificate a plan carries, and the gap table. No command-line parsing here: app/ maps
# its options onto SolveOptions.
add_library(rescueplan_pipeline STATIC
  certificate.cpp
  gap.cpp
  legs.cpp
  methods.cpp
  plan_status.cpp
  smooth_safely.cpp
  solve.cpp
  stage_budget.cpp
)
add_library(rescueplan::pipeline ALIAS rescueplan_pipeline)
target_include_directories(rescueplan_pipeline PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_pipeline
  PUBLIC rescueplan::formulation rescueplan::exact rescueplan::heuristics rescueplan::paths rescueplan::smoothing rescueplan::validation
  PRIVATE fmt::fmt)
rescueplan_warnings(rescueplan_pipeline)
