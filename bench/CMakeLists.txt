# impnav_bench: one Google Benchmark binary with impnav, MuJoCo and (if found) Orocos KDL side by
# side. docs/performance.md has the command, the figures and the machine.
find_package(benchmark REQUIRED)
find_package(mujoco REQUIRED)
find_package(orocos_kdl QUIET)

file(GLOB IMPNAV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(impnav_bench ${IMPNAV_BENCH_SOURCES})
target_include_directories(impnav_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests
  ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_bench PRIVATE impnav benchmark::benchmark benchmark::benchmark_main
  mujoco::mujoco impnav_warnings impnav_build_flags)

# Orocos KDL in its own object library: Debian's KDL 1.5 with Eigen 3.4 crashes on mismatched
# alignment under -march=native, so this translation unit gets -DEIGEN_MAX_ALIGN_BYTES=16 and
# never impnav_build_flags (IMPNAV_NATIVE); it sees no impnav header (orocos/kdl_chain.hpp passes
# plain arrays), so the two Eigen configurations never meet.
if(orocos_kdl_FOUND)
  add_library(impnav_bench_kdl OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/orocos/kdl_bench.cpp)
  target_compile_features(impnav_bench_kdl PRIVATE cxx_std_20)
  target_compile_definitions(impnav_bench_kdl PRIVATE EIGEN_MAX_ALIGN_BYTES=16)
  target_include_directories(impnav_bench_kdl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(impnav_bench_kdl PRIVATE benchmark::benchmark Eigen3::Eigen)
  target_sources(impnav_bench PRIVATE $<TARGET_OBJECTS:impnav_bench_kdl>)
  target_link_libraries(impnav_bench PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(impnav_bench PRIVATE IMPNAV_BENCH_KDL=1)
  message(STATUS "impnav_bench: with Orocos KDL ${orocos_kdl_VERSION}")
else()
  message(STATUS "impnav_bench: Orocos KDL not found, its benchmarks are left out")
endif()
