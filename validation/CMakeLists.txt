# rescueplan::validation: the independent plan validator.
add_library(rescueplan_validation STATIC
  clearance_check.cpp
  event_rules.cpp
  route_safety.cpp
  separation.cpp
  validate.cpp
  violation_code.cpp
)
add_library(rescueplan::validation ALIAS rescueplan_validation)
target_include_directories(rescueplan_validation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_validation PUBLIC rescueplan::formulation rescueplan::geometry PRIVATE fmt::fmt)
rescueplan_warnings(rescueplan_validation)
