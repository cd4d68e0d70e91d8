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
  kml_import.cpp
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
  PRIVATE PROJ::proj LibXml2::LibXml2 fmt::fmt)
rescueplan_warnings(rescueplan_interchange)
