# The published reference data the tests compare with (copies, sources in its README).
set(BIKEOFC_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/reference")
find_package(nlohmann_json 3 REQUIRED)
# GCC 12 reports a false -Wrestrict on std::string's operator+ once it inlines it (its bug
# 105651), as it does in the batches of a unity build, e.g. in GoogleTest's generated test
# names: an error in CI's warnings-as-errors build, and no finding in test code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
# The tests' own code at -O0 in a Release build (core's at -O1, tests/core/CMakeLists.txt): the
# libraries and programs they test are built as they ship (-O3), and the tests call them or wait
# on the processes they start. The objects of the tests but core's took 194 s of CPU at -O1 and
# 156 s at -O0 (ninja logs of clean builds), and the suite used no more CPU at -O0 than at -O1
# (each test's rusage, all of them two at a time: 292 s against 321 s, the Slurm tests' change
# of their polling included; no test took more than 1 s longer).
add_compile_options($<$<CONFIG:Release>:-O0>)
# In batches of 16 (the libraries' are 32): the tests' files name their helpers alike in
# anonymous namespaces (kTrials, Case), which a batch of 32 would put into one unit.
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
# The tests that start processes (runner, dashboard, deploy, slurm, install, python) have a
# COST equal to their TIMEOUT, so that ctest -j starts them first on a clean build, which has
# no timings of earlier runs, and the many quick unit tests fill the slots at the end.

foreach(part core cli spec storage analysis runner dashboard deploy slurm docs install python)
  add_subdirectory(${part})
endforeach()
