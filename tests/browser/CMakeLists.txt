# The mission page in headless Chromium (viewer_test.mjs): node and playwright-core from
# tests/browser/node_modules, Debian's chromium, both installed by scripts/install-deps. A missing one fails
# the test instead of skipping it: the page is only tested in a browser.
find_program(RESCUEPLAN_NODE node)
if(NOT RESCUEPLAN_NODE)
  set(RESCUEPLAN_NODE node)  # ctest then reports it missing, a failure
endif()
add_test(NAME browser.viewer
  COMMAND ${RESCUEPLAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.mjs
          --rescueplan $<TARGET_FILE:rescueplan>
          --data ${PROJECT_SOURCE_DIR}/tests/data/viewer
          --out ${CMAKE_BINARY_DIR}/viewer-test
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(browser.viewer PROPERTIES TIMEOUT 180 LABELS browser)
