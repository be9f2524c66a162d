# deploy/slurm/ against a real Slurm (issue 31): slurm-lab starts a one-node cluster
# (munged, slurmctld, slurmd from Debian's munge and slurm-wlm) on this machine for each
# test; sweeps are submitted with sbatch as an ordinary user. Needs root; skips, saying
# why, without it or without the packages. Label: slurm.
find_package(SQLite3 REQUIRED)
add_executable(slurm_tests slurm_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../runner/runner_harness.cpp)
target_include_directories(slurm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../runner)
target_link_libraries(slurm_tests PRIVATE bikeofc_protocol bikeofc_storage bikeofc_spec
                      SQLite::SQLite3 nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(slurm_tests bikeofc bikeofc-coordinator bikeofc-worker)
target_compile_definitions(slurm_tests PRIVATE
  BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
  BIKEOFC_TEST_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>"
  BIKEOFC_TEST_WORKER="$<TARGET_FILE:bikeofc-worker>"
  BIKEOFC_TEST_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
  BIKEOFC_TEST_SLURM_LAB="${CMAKE_CURRENT_SOURCE_DIR}/slurm-lab"
  # runner_harness.cpp's own settings.
  BIKEOFC_TEST_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  BIKEOFC_TEST_SCHEMAS="${PROJECT_SOURCE_DIR}/schemas")
# A test that cannot start its cluster reports SKIPPED, and ctest counts it so.
gtest_discover_tests(slurm_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slurm TIMEOUT 240 COST 240
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
