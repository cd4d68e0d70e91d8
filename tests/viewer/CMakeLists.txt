# The mission page's writer (viewer/): the inlined JSON, self-containment, the timed tracks, refusals; and
# `rescueplan view` as a subprocess. The page in a browser is tests/browser.
rescueplan_add_test(viewer_tests
  mission_page_test.cpp
  plan_scenario_match_test.cpp
  vehicle_track_test.cpp
  view_command_test.cpp
  LIBS rescueplan::viewer rescueplan::formulation nlohmann_json::nlohmann_json
  DEPENDS rescueplan
)
target_compile_definitions(viewer_tests PRIVATE RESCUEPLAN_BINARY="$<TARGET_FILE:rescueplan>")
target_include_directories(viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
