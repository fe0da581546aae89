find_package(GTest REQUIRED)
find_package(mujoco REQUIRED)
# FCL: the independent oracle of tests/geometry (Debian libfcl-dev); the test binary only, never
# the library.
find_package(fcl REQUIRED)
include(GoogleTest)

# One test binary; sources mirror src/ (tests/model/dynamics_test.cpp tests src/model/dynamics.cpp).
file(GLOB_RECURSE IMPNAV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(impnav_tests ${IMPNAV_TEST_SOURCES})
target_include_directories(impnav_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_tests PRIVATE impnav GTest::gtest GTest::gtest_main mujoco::mujoco impnav_fcl_check
  fmt::fmt nlohmann_json::nlohmann_json yaml-cpp impnav_warnings impnav_build_flags)
target_compile_definitions(impnav_tests PRIVATE
  IMPNAV_CLI_PATH="$<TARGET_FILE:impnav_cli>"
  IMPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPNAV_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(impnav_tests impnav_cli)
if(IMPNAV_PCH)
  target_precompile_headers(impnav_tests PRIVATE <gtest/gtest.h> <Eigen/Dense>
    <nlohmann/json.hpp> <fmt/format.h> <filesystem> <string> <vector>)
endif()
gtest_discover_tests(impnav_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The whole-arm avoidance rates over many seeded scenes (docs/whole-arm.md): a program, not a
# test; built only when asked for (--target impnav_whole_arm_rates).
add_executable(impnav_whole_arm_rates EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/tools/whole_arm_rates.cpp)
target_include_directories(impnav_whole_arm_rates PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_whole_arm_rates PRIVATE impnav impnav_fcl_check impnav_warnings impnav_build_flags)

# One crossing scene step by step (docs/whole-arm.md, "What fails, and why"): built only when
# asked for (--target impnav_whole_arm_trace).
add_executable(impnav_whole_arm_trace EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/tools/whole_arm_trace.cpp)
target_include_directories(impnav_whole_arm_trace PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_whole_arm_trace PRIVATE impnav impnav_fcl_check impnav_warnings impnav_build_flags)

# The trap-escape rates over the seeded trap families (docs/trap-escape.md): a program, not a
# test; built only when asked for (--target impnav_trap_escape_rates).
add_executable(impnav_trap_escape_rates EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/tools/trap_escape_rates.cpp)
target_include_directories(impnav_trap_escape_rates PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_trap_escape_rates PRIVATE impnav impnav_fcl_check impnav_warnings impnav_build_flags)

# One trap-family scene step by step with the escape (docs/trap-escape.md, "Collisions"): built
# only when asked for (--target impnav_trap_escape_trace).
add_executable(impnav_trap_escape_trace EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/tools/trap_escape_trace.cpp)
target_include_directories(impnav_trap_escape_trace PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_trap_escape_trace PRIVATE impnav impnav_warnings impnav_build_flags)

# Why the escape fails, per scene of a family: the episodes' events and a cause of each failure
# (docs/trap-escape.md, "Why the Panda fails"); built only when asked for.
add_executable(impnav_trap_escape_diagnose EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/tools/trap_escape_diagnose.cpp)
target_include_directories(impnav_trap_escape_diagnose PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_trap_escape_diagnose PRIVATE impnav impnav_warnings impnav_build_flags)

# An outside project finds the installed impnav with find_package(impnav).
add_test(NAME find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DIMPNAV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package_consumer.cmake)
# Label no_asan: the installed package carries no sanitizer flags (they are build-only), so an
# outside project cannot link a sanitized libimpnav.a; the release and ci presets test it.
set_tests_properties(find_package_consumer PROPERTIES TIMEOUT 600 LABELS no_asan)

# The report in a real browser (tests/browser, docs/report.md): a fixture writes a report over
# synthesized runs, then Debian's headless Chromium (driven by playwright-core from npm, installed
# by scripts/setup.sh) checks that every picture loaded and the page logged no error.
add_executable(impnav_report_fixture ${CMAKE_CURRENT_SOURCE_DIR}/browser/make_report.cpp)
target_include_directories(impnav_report_fixture PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_report_fixture PRIVATE impnav fmt::fmt nlohmann_json::nlohmann_json
  impnav_warnings impnav_build_flags)
add_test(NAME report_browser_fixture
  COMMAND impnav_report_fixture ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(report_browser_fixture PROPERTIES FIXTURES_SETUP report_browser TIMEOUT 300)
find_program(IMPNAV_NODE NAMES node nodejs)
if(NOT IMPNAV_NODE)
  set(IMPNAV_NODE node)  # the test then fails saying node is missing: run scripts/setup.sh
endif()
add_test(NAME report_browser
  COMMAND ${IMPNAV_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_report.mjs
    ${CMAKE_CURRENT_BINARY_DIR}/browser/report/index.html
    --screenshot ${CMAKE_CURRENT_BINARY_DIR}/browser/report-screenshot.png)
set_tests_properties(report_browser PROPERTIES FIXTURES_REQUIRED report_browser TIMEOUT 300)

# The 3-D views (view.html, docs/report.md) in the same browser, with software WebGL: `impnav run`
# writes a thesis elbow3 run around a sphere, a planar2 run around a circle, a planar2 run
# after a moving target, a Panda run to a pose (an arm from a file, drawn as its collision
# shapes) and a Panda run whose forearm is pushed under a bar (whole-arm repulsion: the pairs of
# its link shapes) (the viewer bundle comes from view/, built by scripts/setup.sh), and
# check_view.mjs opens each one.
# (not under browser/: the report fixture empties that folder first)
set(IMPNAV_VIEW_RUNS ${CMAKE_CURRENT_BINARY_DIR}/browser_views)
add_test(NAME view_browser_fixture
  COMMAND impnav_cli run --quiet --out ${IMPNAV_VIEW_RUNS}
    ${PROJECT_SOURCE_DIR}/scenarios/thesis/fig4_3_4.yaml
    ${PROJECT_SOURCE_DIR}/scenarios/thesis/fig4_2_2.yaml
    ${PROJECT_SOURCE_DIR}/scenarios/thesis/fig3_5_3.yaml
    ${PROJECT_SOURCE_DIR}/scenarios/examples/17_panda_pose.yaml
    ${PROJECT_SOURCE_DIR}/scenarios/examples/18_panda_bar.yaml)
set_tests_properties(view_browser_fixture PROPERTIES FIXTURES_SETUP view_browser TIMEOUT 300)
# ... and synthesized runs with every obstacle shape the page draws, moving ones among them (and
# a Panda run given obstacles afterwards: the closest-point pairs of its link shapes).
add_executable(impnav_view_fixture ${CMAKE_CURRENT_SOURCE_DIR}/browser/make_views.cpp)
target_include_directories(impnav_view_fixture PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_view_fixture PRIVATE impnav fmt::fmt nlohmann_json::nlohmann_json
  impnav_warnings impnav_build_flags)
add_test(NAME view_shapes_fixture
  COMMAND impnav_view_fixture ${CMAKE_CURRENT_BINARY_DIR}/browser_shapes
    ${PROJECT_SOURCE_DIR}/view/dist/viewer.js)
set_tests_properties(view_shapes_fixture PROPERTIES FIXTURES_SETUP view_browser TIMEOUT 300)
add_test(NAME view_browser
  COMMAND ${IMPNAV_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_view.mjs
    ${IMPNAV_VIEW_RUNS}/fig4_3_4/view.html ${IMPNAV_VIEW_RUNS}/fig4_2_2/view.html
    ${IMPNAV_VIEW_RUNS}/fig3_5_3/view.html
    ${IMPNAV_VIEW_RUNS}/17_panda_pose/view.html ${IMPNAV_VIEW_RUNS}/18_panda_bar/view.html
    ${CMAKE_CURRENT_BINARY_DIR}/browser_shapes/shapes_spatial/view.html
    ${CMAKE_CURRENT_BINARY_DIR}/browser_shapes/shapes_planar/view.html
    ${CMAKE_CURRENT_BINARY_DIR}/browser_shapes/shapes_panda/view.html
    --screenshot-dir ${IMPNAV_VIEW_RUNS})
set_tests_properties(view_browser PROPERTIES FIXTURES_REQUIRED view_browser TIMEOUT 300)

# The layers (docs/architecture.md): no file of a lower layer includes a header of a higher one.
add_test(NAME layers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
# ... and the check does catch one (a fixture tree whose model header includes io).
add_test(NAME layers_catches_an_upward_include
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layers/upward -DMIN_FILES=1
    -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layers_catches_an_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "include/impnav/model/bad.hpp: #include \"impnav/io/scenario.hpp\": model may not include io")
