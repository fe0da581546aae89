# The 3-D view's bundle, view/dist/viewer.js: three.js (npm, pinned in package-lock.json) and
# view/src bundled by esbuild (`npm run build`). scripts/setup.sh installs the npm packages and
# builds it once; here it is rebuilt whenever view/src changes, when the packages are installed.
# Without them impnav writes no view.html and says so once (docs/report.md).
find_program(IMPNAV_NPM NAMES npm)
if(IMPNAV_NPM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three/package.json
   AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild/package.json)
  file(GLOB IMPNAV_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_SOURCE_DIR}/dist/viewer.js
    COMMAND ${IMPNAV_NPM} run --silent build
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    DEPENDS ${IMPNAV_VIEW_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    COMMENT "Bundling the 3-D viewer (view/dist/viewer.js)")
  add_custom_target(impnav_viewer ALL DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dist/viewer.js)
  add_dependencies(impnav_cli impnav_viewer)
endif()
