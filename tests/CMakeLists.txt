find_package(GTest REQUIRED)
find_package(mujoco REQUIRED)
include(GoogleTest)

# One test binary; sources mirror src/ (tests/model/dynamics_test.cpp tests src/model/dynamics.cpp).
file(GLOB_RECURSE IMPNAV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(impnav_tests ${IMPNAV_TEST_SOURCES})
target_include_directories(impnav_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_tests PRIVATE impnav GTest::gtest GTest::gtest_main mujoco::mujoco
  fmt::fmt nlohmann_json::nlohmann_json yaml-cpp impnav_warnings impnav_build_flags)
target_compile_definitions(impnav_tests PRIVATE
  IMPNAV_CLI_PATH="$<TARGET_FILE:impnav_cli>"
  IMPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPNAV_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(impnav_tests impnav_cli)
gtest_discover_tests(impnav_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# An outside project finds the installed impnav with find_package(impnav).
add_test(NAME find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DIMPNAV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package_consumer.cmake)
set_tests_properties(find_package_consumer PROPERTIES TIMEOUT 600)
