# The Python package `bikeofc` (docs/PYTHON.md): the pure-Python half (bikeofc/*.py, the
# stub) and the native module bikeofc._bikeofc, which links the core and the command line's
# result rows (cli/report/, bikeofc_cli_results) so that Python computes nothing of its own.
# Built into build/python/bikeofc (PYTHONPATH=build/python imports it); installed into
# BIKEOFC_PYTHON_INSTALL_DIR.
#
# Not in a sanitizer build (scripts/sanitize): an instrumented module cannot be loaded by the
# uninstrumented interpreter (ASan's runtime must come first), so it could not be tested.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bikeofc_python_build_type)
if(BIKEOFC_SANITIZE OR "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bikeofc_python_build_type}}" MATCHES "-fsanitize")
  message(STATUS "The Python package is not built with sanitizers")
  set(BIKEOFC_PYTHON_VERSION "" CACHE INTERNAL "")
  return()
endif()

# Debian's interpreter, where Debian's numpy and pandas live: a python3 earlier on the PATH
# (pyenv, a virtualenv) would build a module that Debian's interpreter cannot import.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# For the suite (tests/python) and the Debian package's dependencies (cmake/Packaging.cmake).
set(BIKEOFC_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
set(BIKEOFC_PYTHON_VERSION "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}" CACHE INTERNAL "")
find_package(pybind11 2.6 CONFIG REQUIRED)  # scripts/setup installs pybind11-dev
# Debian's layout for /usr (the package's prefix); with another prefix, PYTHONPATH names it.
set(BIKEOFC_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python package, relative to the prefix")

set(BIKEOFC_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR})
# NO_EXTRAS: no link-time optimisation (it would only slow the link; the module's own code
# is glue) and no stripping; hidden visibility is what pybind11 asks for.
pybind11_add_module(bikeofc_python MODULE NO_EXTRAS src/module.cpp src/point_functions.cpp)
target_link_libraries(bikeofc_python PRIVATE bikeofc_cli_results)
set_target_properties(bikeofc_python PROPERTIES OUTPUT_NAME _bikeofc CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON
                      LIBRARY_OUTPUT_DIRECTORY ${BIKEOFC_PYTHON_BUILD_DIR}/bikeofc)

# The pure-Python files, copied beside the module in the build tree.
file(GLOB BIKEOFC_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bikeofc/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/bikeofc/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/bikeofc/py.typed)
set(BIKEOFC_PYTHON_COPIES)
foreach(file ${BIKEOFC_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  set(copy ${BIKEOFC_PYTHON_BUILD_DIR}/bikeofc/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${file} ${copy}
                     DEPENDS ${file} VERBATIM)
  list(APPEND BIKEOFC_PYTHON_COPIES ${copy})
endforeach()
add_custom_target(bikeofc_python_files ALL DEPENDS ${BIKEOFC_PYTHON_COPIES})
add_dependencies(bikeofc_python bikeofc_python_files)
# In the build tree only: the sweeps run this build's `bikeofc` (bikeofc.executable()).
file(GENERATE OUTPUT ${BIKEOFC_PYTHON_BUILD_DIR}/bikeofc/_build_paths.py
     CONTENT "BIKEOFC_EXECUTABLE = \"$<TARGET_FILE:bikeofc>\"\n")

install(TARGETS bikeofc_python LIBRARY DESTINATION ${BIKEOFC_PYTHON_INSTALL_DIR}/bikeofc)
install(FILES ${BIKEOFC_PYTHON_FILES} DESTINATION ${BIKEOFC_PYTHON_INSTALL_DIR}/bikeofc)
