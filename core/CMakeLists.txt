# rescueplan::core: the few header-only types every module shares, below geometry: the random generator
# (random.h), the dense distance matrix (distance_matrix.h) and the XML/HTML escape (markup_escape.h). No
# dependencies.
add_library(rescueplan_core INTERFACE)
add_library(rescueplan::core ALIAS rescueplan_core)
target_include_directories(rescueplan_core INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_features(rescueplan_core INTERFACE cxx_std_20)
