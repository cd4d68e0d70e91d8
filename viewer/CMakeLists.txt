# rescueplan::viewer: the mission page (`rescueplan view`), one self-contained HTML file. Its sources are
# real files here (viewer.html, viewer.css, viewer.js), embedded into the library at build time.
set(viewer_assets page_html=${CMAKE_CURRENT_SOURCE_DIR}/viewer.html
                  style=${CMAKE_CURRENT_SOURCE_DIR}/viewer.css
                  script=${CMAKE_CURRENT_SOURCE_DIR}/viewer.js)
list(JOIN viewer_assets "|" viewer_assets)  # one command-line argument
set(viewer_assets_header ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer/viewer_assets.h)
add_custom_command(
  OUTPUT ${viewer_assets_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${viewer_assets_header} "-DASSETS=${viewer_assets}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html
          ${CMAKE_CURRENT_SOURCE_DIR}/viewer.css ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js
  COMMENT "Embedding the mission page's HTML, CSS and JavaScript"
  VERBATIM)

add_library(rescueplan_viewer STATIC
  mission_page.cpp
  plan_scenario_match.cpp
  vehicle_track.cpp
  ${viewer_assets_header}
)
add_library(rescueplan::viewer ALIAS rescueplan_viewer)
target_include_directories(rescueplan_viewer
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rescueplan_viewer
  PUBLIC rescueplan::formulation nlohmann_json::nlohmann_json
  PRIVATE rescueplan::validation fmt::fmt)
rescueplan_warnings(rescueplan_viewer)
