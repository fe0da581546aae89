# libFuzzer targets (IMPNAV_BUILD_FUZZERS=ON; clang only: `cmake --preset fuzz`). See
# docs/robustness.md for how they are run and what they check.
#   fuzz_scenario      parseScenario on arbitrary bytes: a Scenario or impnav::Error, nothing else
#   fuzz_inspect_line  the `impnav inspect --batch` line parser (parseNumberList, parseFiniteDouble)
#   fuzz_urdf          loadUrdfString on arbitrary bytes: a Chain with finite dynamics, or impnav::Error
# Seed corpora: fuzz/corpus/<target>/ (read-only inputs; give the fuzzer a scratch folder first).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IMPNAV_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++ "
                      "(or `cmake --preset fuzz`)")
endif()

# Coverage instrumentation for the code under test (the library), the driver for the targets.
target_compile_options(impnav PRIVATE -fsanitize=fuzzer-no-link)

foreach(name fuzz_scenario fuzz_inspect_line fuzz_urdf)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE impnav impnav_warnings impnav_build_flags)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# fuzz_scenario also runs a few steps of every scenario it accepts and writes its outputs.
target_link_libraries(fuzz_scenario PRIVATE nlohmann_json::nlohmann_json)
