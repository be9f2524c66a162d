# The published reference data the tests compare with (copies, sources in its README).
set(BIKEOFC_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/reference")
find_package(nlohmann_json 3 REQUIRED)
# The tests that start processes (runner, dashboard, deploy, slurm, install, python) have a
# COST equal to their TIMEOUT, so that ctest -j starts them first on a clean build, which has
# no timings of earlier runs, and the many quick unit tests fill the slots at the end.

foreach(part core cli spec storage analysis runner dashboard deploy slurm docs install python)
  add_subdirectory(${part})
endforeach()
