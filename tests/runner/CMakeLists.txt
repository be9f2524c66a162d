# The runner: job planning and the protocol in process, then the acceptance tests that
# start the real binaries (coordinator, workers, bikeofc) on loopback DDS, each test on
# its own DDS domain and in its own temporary directory (runner_harness.hpp).
find_package(SQLite3 REQUIRED)
add_executable(runner_tests job_plan_test.cpp job_scheduler_test.cpp result_buffer_test.cpp protocol_test.cpp runner_test.cpp reproduction_test.cpp stability_runner_test.cpp runner_harness.cpp)
target_link_libraries(runner_tests PRIVATE bikeofc_coordinator bikeofc_protocol bikeofc_storage bikeofc_spec
                      SQLite::SQLite3 nlohmann_json::nlohmann_json GTest::gtest_main)
# An outsider that forges results (forged_results_test.cpp), from the message types alone.
add_executable(result_forger result_forger.cpp)
target_link_libraries(result_forger PRIVATE bikeofc_protocol nlohmann_json::nlohmann_json)
add_dependencies(runner_tests bikeofc bikeofc-coordinator bikeofc-worker)
target_compile_definitions(runner_tests PRIVATE
  BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
  BIKEOFC_TEST_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>"
  BIKEOFC_TEST_WORKER="$<TARGET_FILE:bikeofc-worker>"
  BIKEOFC_TEST_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  BIKEOFC_TEST_SCHEMAS="${PROJECT_SOURCE_DIR}/schemas")
gtest_discover_tests(runner_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runner TIMEOUT 120)

# The runner's integrity under faults and adversaries (issue 10): hung threads, kill storms,
# forged results, a full disk, a million-point spec. Longer than the others: their own
# executable and time limit.
add_executable(runner_integrity_tests integrity_test.cpp forged_results_test.cpp disk_full_test.cpp
               large_spec_test.cpp runner_harness.cpp)
target_link_libraries(runner_integrity_tests PRIVATE bikeofc_coordinator bikeofc_protocol bikeofc_storage
                      bikeofc_spec SQLite::SQLite3 nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(runner_integrity_tests bikeofc bikeofc-coordinator bikeofc-worker result_forger)
target_compile_definitions(runner_integrity_tests PRIVATE
  BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
  BIKEOFC_TEST_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>"
  BIKEOFC_TEST_WORKER="$<TARGET_FILE:bikeofc-worker>"
  BIKEOFC_TEST_FORGER="$<TARGET_FILE:result_forger>"
  BIKEOFC_TEST_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  BIKEOFC_TEST_SCHEMAS="${PROJECT_SOURCE_DIR}/schemas")
gtest_discover_tests(runner_integrity_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "runner;integrity" TIMEOUT 400)

# Deployments (issue 10): how a process finds its deployment, private runs, one coordinator
# per deployment, and what an outsider on the domain sees. The process tests start the
# real binaries, each test on its own DDS domain and in its own temporary directory.
add_executable(deployment_tests deployment_resolution_test.cpp private_run_test.cpp coordinator_presence_test.cpp
               runner_harness.cpp)
target_link_libraries(deployment_tests PRIVATE bikeofc_protocol bikeofc_storage bikeofc_spec
                      SQLite::SQLite3 nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(deployment_tests bikeofc bikeofc-coordinator bikeofc-worker dds_outsider)
target_compile_definitions(deployment_tests PRIVATE
  BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
  BIKEOFC_TEST_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>"
  BIKEOFC_TEST_WORKER="$<TARGET_FILE:bikeofc-worker>"
  BIKEOFC_TEST_OUTSIDER="$<TARGET_FILE:dds_outsider>"
  BIKEOFC_TEST_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  BIKEOFC_TEST_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
  BIKEOFC_TEST_SCHEMAS="${PROJECT_SOURCE_DIR}/schemas")
gtest_discover_tests(deployment_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runner TIMEOUT 120)
