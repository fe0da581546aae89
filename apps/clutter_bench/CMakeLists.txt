# impnav_clutter_bench: the cluttered-workspace benchmark (docs/benchmark.md). OMPL (Debian
# libompl-dev) and FCL (libfcl-dev, through the checker target impnav_fcl_check) are linked to
# this program (and FCL to the tests) only, never to libimpnav or the
# impnav CLI; without OMPL the program is left out.
find_package(ompl QUIET)
if(NOT ompl_FOUND OR NOT TARGET impnav_fcl_check)
  message(STATUS "impnav_clutter_bench: OMPL or FCL not found (scripts/setup.sh installs them), left out")
  return()
endif()
# Debian's omplConfig.cmake lists the Boost development links (libboost_serialization.so, ...) in
# OMPL_LIBRARIES, which libompl-dev does not install; libompl.so itself is enough (it names its
# Boost runtime libraries).
find_library(IMPNAV_OMPL_LIBRARY ompl HINTS ${OMPL_LIBRARY_DIR} REQUIRED)
add_executable(impnav_clutter_bench main.cpp rrt_connect.cpp results.cpp)
target_include_directories(impnav_clutter_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(impnav_clutter_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(impnav_clutter_bench PRIVATE impnav impnav_fcl_check ${IMPNAV_OMPL_LIBRARY} CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json impnav_warnings impnav_build_flags)
message(STATUS "impnav_clutter_bench: with OMPL ${OMPL_VERSION}")

# A handful of problems with 1 and 2 threads: the same results (tests/bench/clutter_determinism.cmake).
if(IMPNAV_BUILD_TESTS)
  add_test(NAME clutter_bench_determinism
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:impnav_clutter_bench>
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/determinism
      -P ${PROJECT_SOURCE_DIR}/tests/bench/clutter_determinism.cmake)
  set_tests_properties(clutter_bench_determinism PROPERTIES TIMEOUT 120)
endif()
