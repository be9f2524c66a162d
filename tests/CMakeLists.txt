# The published reference data the tests compare with (copies, sources in its README).
set(BIKEOFC_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/reference")
find_package(nlohmann_json 3 REQUIRED)

foreach(part core cli spec storage analysis runner dashboard deploy slurm docs install python)
  add_subdirectory(${part})
endforeach()
