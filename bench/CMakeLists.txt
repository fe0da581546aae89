find_package(benchmark REQUIRED)
find_package(mujoco REQUIRED)
file(GLOB IMPNAV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(impnav_bench ${IMPNAV_BENCH_SOURCES})
target_include_directories(impnav_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(impnav_bench PRIVATE impnav benchmark::benchmark benchmark::benchmark_main
  mujoco::mujoco impnav_warnings impnav_build_flags)
