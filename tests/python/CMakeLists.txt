# The Python package's suite (pytest, from Debian: python3-pytest) on the build's package and
# program, with Debian's interpreter (python/CMakeLists.txt). Label: python. pytest exits 5
# when it collects no test: a failure here, as every nonzero exit is.
if(NOT TARGET bikeofc_python)  # a sanitizer build (python/CMakeLists.txt)
  return()
endif()
add_test(NAME Python.PackageMatchesTheCommandLine
         COMMAND ${BIKEOFC_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(Python.PackageMatchesTheCommandLine PROPERTIES
  LABELS python TIMEOUT 900 COST 900
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;BIKEOFC_EXECUTABLE=$<TARGET_FILE:bikeofc>;BIKEOFC_SOURCE_DIR=${PROJECT_SOURCE_DIR};CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml;BIKEOFC_FIGURE_DIR=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
