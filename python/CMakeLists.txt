# The Python module `impnav` (docs/python.md): the package python/impnav/ (pure Python: run(),
# sweep(), the result objects, the type stub) around the extension impnav._core (python/src/, one
# binding file per area), linked statically with libimpnav.
#
# The build tree holds the importable package in ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH there);
# `cmake --install` puts it into <prefix>/${IMPNAV_PYTHON_INSTALL_DIR} (default
# lib/python3.X/dist-packages, on Debian's sys.path for the prefixes /usr and /usr/local).
#
# The interpreter is Debian's python3 (/usr/bin/python3), whose numpy and pytest scripts/setup.sh
# installs; -DPython3_EXECUTABLE=... picks another (it needs numpy, and pytest for the tests).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the module is built for")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

file(GLOB IMPNAV_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(impnav_python MODULE ${IMPNAV_PYTHON_SOURCES})
set_target_properties(impnav_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/impnav)
target_compile_definitions(impnav_python PRIVATE IMPNAV_VERSION="${PROJECT_VERSION}")
target_link_libraries(impnav_python PRIVATE impnav fmt::fmt impnav_warnings impnav_build_flags)

# The pure-Python part next to the extension, so that the build tree is importable.
set(IMPNAV_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(f IN LISTS IMPNAV_PYTHON_FILES)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/impnav/${f} ${CMAKE_CURRENT_BINARY_DIR}/impnav/${f} COPYONLY)
endforeach()

set(IMPNAV_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE PATH
  "Where cmake --install puts the package impnav (relative to the prefix, or absolute)")
install(TARGETS impnav_python LIBRARY DESTINATION ${IMPNAV_PYTHON_INSTALL_DIR}/impnav)
list(TRANSFORM IMPNAV_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/impnav/)
install(FILES ${IMPNAV_PYTHON_FILES} DESTINATION ${IMPNAV_PYTHON_INSTALL_DIR}/impnav)

if(IMPNAV_BUILD_TESTS)
  # pytest over python/tests; PYTHONPATH is the build's package, the CLI is this build's.
  # pytest exits 5 when it collects no test, and tests/conftest.py fails the session when fewer
  # tests than expected were collected or any was skipped: neither can pass silently.
  add_test(NAME python
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};IMPNAV_CLI=$<TARGET_FILE:impnav_cli>;IMPNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR};IMPNAV_BUILD_DIR=${PROJECT_BINARY_DIR};IMPNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
endif()
