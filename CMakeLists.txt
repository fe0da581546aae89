cmake_minimum_required(VERSION 3.25)
project(impnav VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Robot-arm control with reactive collision avoidance by artificial impedance")

option(IMPNAV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(IMPNAV_BUILD_BENCH "Build the Google Benchmark binary" ON)
option(IMPNAV_BUILD_EXAMPLES "Build the numbered examples" ON)
option(IMPNAV_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
# The cluttered-workspace benchmark program (apps/clutter_bench, docs/benchmark.md): links OMPL
# and FCL, left out when they are not installed.
option(IMPNAV_BUILD_CLUTTER_BENCH "Build impnav_clutter_bench (needs libompl-dev, libfcl-dev)" ON)
option(IMPNAV_WARNINGS_AS_ERRORS "Treat warnings on impnav's own targets as errors" OFF)
option(IMPNAV_NATIVE "Compile with -march=native (local benchmarking only; not portable)" OFF)
option(IMPNAV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# The Python module (python/, docs/python.md). OFF in the asan and fuzz presets: a sanitized
# extension cannot be loaded by a normal python3.
option(IMPNAV_BUILD_PYTHON "Build the Python module impnav (pybind11, numpy)" ON)
# Precompiled headers for the test binary and the CLI (never the library: its headers must stay
# self-contained for the projects that include them). The heavy third-party headers (CLI11,
# GoogleTest, Eigen, nlohmann-json) are then parsed once per target instead of once per file.
# The presets turn it on.
option(IMPNAV_PCH "Precompile the third-party headers of the tests and the CLI" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)   # URDF arms (config package of Debian's liburdfdom-dev)
find_package(mujoco REQUIRED)    # MJCF arms are read through MuJoCo's own parser

# Warnings and sanitizer flags go on our own targets only (never global: they must not leak into
# projects that use the library).
add_library(impnav_warnings INTERFACE)
target_compile_options(impnav_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${IMPNAV_WARNINGS_AS_ERRORS}>:-Werror>)
add_library(impnav_build_flags INTERFACE)
if(IMPNAV_NATIVE)
  target_compile_options(impnav_build_flags INTERFACE -march=native)
endif()
if(IMPNAV_SANITIZE)
  # GCC warns falsely under the sanitizers (its manual: "sanitizers tend to increase the rate of
  # false positive warnings, most notably those around -Wmaybe-uninitialized"), e.g. inside
  # libstdc++'s <regex>: keep -Werror for everything else.
  target_compile_options(impnav_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(impnav_build_flags INTERFACE -fsanitize=address,undefined)
endif()

file(GLOB_RECURSE IMPNAV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(impnav ${IMPNAV_SOURCES})
add_library(impnav::impnav ALIAS impnav)
target_compile_features(impnav PUBLIC cxx_std_20)
target_include_directories(impnav PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(impnav PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp fmt::fmt nlohmann_json::nlohmann_json urdfdom::urdfdom_model mujoco::mujoco
  $<BUILD_INTERFACE:impnav_warnings> $<BUILD_INTERFACE:impnav_build_flags>)
set_target_properties(impnav PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The bundled arms (robots/*.urdf): found next to the sources from the build tree, under
# share/impnav/robots when installed (src/model/bundled_arms.cpp).
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/model/bundled_arms.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS IMPNAV_SOURCE_ROBOTS="${CMAKE_CURRENT_SOURCE_DIR}/robots"
  IMPNAV_INSTALL_ROBOTS="${CMAKE_INSTALL_PREFIX}/share/impnav/robots")

add_executable(impnav_cli)
file(GLOB IMPNAV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/impnav/*.cpp)
target_sources(impnav_cli PRIVATE ${IMPNAV_CLI_SOURCES})
set_target_properties(impnav_cli PROPERTIES OUTPUT_NAME impnav)
target_link_libraries(impnav_cli PRIVATE impnav CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  yaml-cpp impnav_warnings impnav_build_flags)
if(IMPNAV_PCH)
  target_precompile_headers(impnav_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/format.h>
    <Eigen/Dense> <filesystem> <string> <vector>)
endif()
# The CLI finds the bundled scenarios next to the sources when run from the build tree, and under
# share/impnav when installed.
target_compile_definitions(impnav_cli PRIVATE
  IMPNAV_VERSION="${PROJECT_VERSION}"
  IMPNAV_SOURCE_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  IMPNAV_INSTALL_SCENARIOS="${CMAKE_INSTALL_PREFIX}/share/impnav/scenarios"
  IMPNAV_SOURCE_VIEWER="${CMAKE_CURRENT_SOURCE_DIR}/view/dist/viewer.js"
  IMPNAV_INSTALL_VIEWER="${CMAKE_INSTALL_PREFIX}/share/impnav/view/viewer.js")

add_subdirectory(view)  # the 3-D view's bundle (view/CMakeLists.txt)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS impnav EXPORT impnavTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS impnav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/impnav/scenarios)
# The 3-D view's bundle (three.js + view/src), built by scripts/setup.sh; no views without it.
install(FILES view/dist/viewer.js DESTINATION ${CMAKE_INSTALL_DATADIR}/impnav/view OPTIONAL)
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/impnav/robots)
install(EXPORT impnavTargets NAMESPACE impnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/impnav)
configure_package_config_file(cmake/impnavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/impnavConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/impnav)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/impnavConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/impnavConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/impnavConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/impnav)

# The independent FCL checker of arm postures (fcl_check/, header-only): for the tests and
# impnav_clutter_bench only, never for libimpnav or the CLI.
find_package(fcl QUIET)
if(fcl_FOUND)
  add_subdirectory(fcl_check)
endif()

if(IMPNAV_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(IMPNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(IMPNAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(IMPNAV_BUILD_CLUTTER_BENCH)
  add_subdirectory(apps/clutter_bench)
endif()
if(IMPNAV_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(IMPNAV_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
