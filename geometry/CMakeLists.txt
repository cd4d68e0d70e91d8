# rescueplan::geometry: planar types, and (inside its sources only) CGAL's exact predicates.
add_library(rescueplan_geometry INTERFACE)
add_library(rescueplan::geometry ALIAS rescueplan_geometry)
target_include_directories(rescueplan_geometry INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_features(rescueplan_geometry INTERFACE cxx_std_20)
