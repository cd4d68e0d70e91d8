# rescueplan::geometry: planar types, obstacle sets per vehicle kind, the validity checker, and exact
# geodesics among discs. CGAL's exact predicates are used inside the sources only: the public headers speak
# Point / Disc / Path, and CGAL is linked PRIVATE so it never reaches users' include paths.
add_library(rescueplan_geometry STATIC
  obstacles.cpp
  path.cpp
  exact_predicates.cpp
  disc_index.cpp
  clearance.cpp
  obstacle_field.cpp
  tangents.cpp
  boundary_arcs.cpp
  visibility_graph.cpp
  geodesic_search.cpp
  shortest_paths.cpp
  geodesic_matrix.cpp
  sampling.cpp
  turning_radius.cpp
  enclosing_circle.cpp
)
add_library(rescueplan::geometry ALIAS rescueplan_geometry)
target_include_directories(rescueplan_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_features(rescueplan_geometry PUBLIC cxx_std_20)
find_package(Threads REQUIRED)  # the distance matrix's rows
target_link_libraries(rescueplan_geometry PUBLIC rescueplan::core PRIVATE CGAL::CGAL Threads::Threads)
rescueplan_warnings(rescueplan_geometry)
