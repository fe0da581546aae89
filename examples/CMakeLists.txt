# Numbered examples, one idea each; built with the project so that they never rot.
file(GLOB IMPNAV_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.cpp)
foreach(src ${IMPNAV_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
  target_link_libraries(example_${name} PRIVATE impnav impnav_warnings)
endforeach()
