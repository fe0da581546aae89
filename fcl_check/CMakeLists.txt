# impnav_fcl_check: the independent FCL checker of an arm's postures (impnav_fcl/arm_checker.hpp),
# header-only, for the tests and impnav_clutter_bench. FCL (Debian libfcl-dev) never enters
# libimpnav or the impnav CLI: only what links this target links FCL.
add_library(impnav_fcl_check INTERFACE)
target_include_directories(impnav_fcl_check INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impnav_fcl_check INTERFACE impnav fcl)
