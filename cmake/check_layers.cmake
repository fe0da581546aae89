# The layers of impnav, bottom to top (docs/architecture.md). A file of one layer may include the
# headers of its own layer and of the layers below it, never of a layer above: this script,
# run by CTest (test "layers"), fails naming every file and line that does.
#   cmake -DSOURCE_DIR=<repo> [-DMIN_FILES=20] -P cmake/check_layers.cmake
set(IMPNAV_LAYERS core geometry model control sim io report sweep bench)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_layers: pass -DSOURCE_DIR=<the repository>")
endif()

set(violations "")
set(checked 0)
list(LENGTH IMPNAV_LAYERS layer_count)
foreach(layer IN LISTS IMPNAV_LAYERS)
  list(FIND IMPNAV_LAYERS ${layer} rank)
  file(GLOB_RECURSE files
    ${SOURCE_DIR}/include/impnav/${layer}/*.hpp ${SOURCE_DIR}/src/${layer}/*.hpp
    ${SOURCE_DIR}/src/${layer}/*.cpp)
  foreach(f IN LISTS files)
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"impnav/")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"impnav/([a-z_]+)/.*" "\\1" used "${line}")
      list(FIND IMPNAV_LAYERS ${used} used_rank)
      if(used_rank EQUAL -1)
        list(APPEND violations "${f}: ${line}: impnav/${used}/ is no layer (add it to IMPNAV_LAYERS)")
      elseif(used_rank GREATER rank)
        file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
        list(APPEND violations "${rel}: ${line}: ${layer} may not include ${used} (a higher layer)")
      endif()
    endforeach()
  endforeach()
endforeach()

# Every folder of include/impnav and src is a layer (a new one must be placed in the order).
file(GLOB dirs LIST_DIRECTORIES true ${SOURCE_DIR}/include/impnav/* ${SOURCE_DIR}/src/*)
foreach(d IN LISTS dirs)
  if(IS_DIRECTORY ${d})
    get_filename_component(name ${d} NAME)
    list(FIND IMPNAV_LAYERS ${name} r)
    if(r EQUAL -1)
      list(APPEND violations "${d}: not a layer of IMPNAV_LAYERS in cmake/check_layers.cmake")
    endif()
  endif()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "check_layers: a lower layer includes a higher one:\n  ${text}")
endif()
if(NOT MIN_FILES)
  set(MIN_FILES 20)
endif()
if(checked LESS MIN_FILES)
  message(FATAL_ERROR "check_layers: only ${checked} files found under ${SOURCE_DIR}: wrong folder?")
endif()
message(STATUS "check_layers: ${checked} files, layers ${IMPNAV_LAYERS}: no upward include")
