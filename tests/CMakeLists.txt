# The published reference data the tests compare with (copies, sources in its README).
set(BIKEOFC_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/reference")
find_package(nlohmann_json 3 REQUIRED)
# GCC 12 reports a false -Wrestrict on std::string's operator+ once it inlines it (its bug
# 105651), as it does in the batches of a unity build, e.g. in GoogleTest's generated test
# names: an error in CI's warnings-as-errors build, and no finding in test code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
# The tests' own code at -O1 in a Release build: the libraries and programs they test are built
# as they ship (-O3), and the tests, which call them or wait on the processes they start, compile
# in 60-75% of the time (runner_tests' batch 15 s against 24 s, core_tests' 53 s against 69 s).
add_compile_options($<$<CONFIG:Release>:-O1>)
# The tests that start processes (runner, dashboard, deploy, slurm, install, python) have a
# COST equal to their TIMEOUT, so that ctest -j starts them first on a clean build, which has
# no timings of earlier runs, and the many quick unit tests fill the slots at the end.

foreach(part core cli spec storage analysis runner dashboard deploy slurm docs install python)
  add_subdirectory(${part})
endforeach()
