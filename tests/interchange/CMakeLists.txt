# Tests of rescueplan::interchange: the projection against PROJ's geodesic, import, export, round trips,
# the published formats' rules, and golden files (tests/data/interchange/).
rescueplan_add_test(interchange_tests
  georeference_test.cpp
  scenario_origin_test.cpp
  import_test.cpp
  export_test.cpp
  round_trip_test.cpp
  path_thinning_test.cpp
  golden_test.cpp
  hostile_input_test.cpp
  LIBS rescueplan::interchange rescueplan::formulation PROJ::proj LibXml2::LibXml2 nlohmann_json::nlohmann_json
)

# The `import` and `export` commands run as subprocesses: exit codes, messages, no partial output.
rescueplan_add_test(interchange_cli_tests
  cli_test.cpp
  LIBS rescueplan::formulation nlohmann_json::nlohmann_json
  DEPENDS rescueplan
)
target_compile_definitions(interchange_cli_tests PRIVATE RESCUEPLAN_BINARY="$<TARGET_FILE:rescueplan>")
target_include_directories(interchange_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
