# rescueplan::interchange: scenarios and plans on real maps. Georeferencing through PROJ (local metres <->
# WGS84), import from GeoJSON and KML (libxml2), export to GeoJSON, KML, QGroundControl .plan and QGC WPL
# 110 mission files (docs/geographic.md). Reads the model (formulation) and the geometry; nothing after it
# but the CLI depends on it.
add_library(rescueplan_interchange STATIC
  atomic_folder.cpp
  fleet_file.cpp
  geojson_export.cpp
  geojson_import.cpp
  georeference.cpp
  kml_export.cpp
  mission_files.cpp
  mission_items.cpp
  path_thinning.cpp
  plan_geometry.cpp
  scenario_from_features.cpp
)
add_library(rescueplan::interchange ALIAS rescueplan_interchange)
target_include_directories(rescueplan_interchange PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rescueplan_interchange
  PUBLIC rescueplan::formulation rescueplan::geometry nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
rescueplan_warnings(rescueplan_interchange)

# PROJ and the KML reader (libxml2): a solver part, loaded by the executable when first used
# (cmake/SolverModules.cmake).
rescueplan_solver_part(geodata rescueplan_interchange_geodata
  SOURCES projection.cpp kml_import.cpp
  MODULE_SOURCES geodata_module.cpp
  STUB_SOURCES geodata_module_stubs.cpp
  LIBRARIES fmt::fmt nlohmann_json::nlohmann_json PROJ::proj LibXml2::LibXml2
  DEPENDS rescueplan::formulation rescueplan::geometry
  CALLS rescueplan_interchange)
rescueplan_use_solver_part(rescueplan_interchange rescueplan_interchange_geodata)
