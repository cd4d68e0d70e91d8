# rescueplan::core: the few types every module shares, below geometry: the random generator (random.h), the
# dense distance matrix (distance_matrix.h), the XML/HTML escape (markup_escape.h), and the loader of the
# solver modules (solver_module.h). No dependencies.
add_library(rescueplan_core STATIC solver_module.cpp)
add_library(rescueplan::core ALIAS rescueplan_core)
target_include_directories(rescueplan_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_features(rescueplan_core PUBLIC cxx_std_20)
target_link_libraries(rescueplan_core PUBLIC ${CMAKE_DL_LIBS})
rescueplan_warnings(rescueplan_core)
