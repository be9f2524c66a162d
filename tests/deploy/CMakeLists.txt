# The deployment (issue 6): the files in deploy/ on their own, then multi-host sweeps and
# DDS Security across three network namespaces (netns-lab), every process started
# through deploy/bin/bikeofc-launch with deploy/bikeofc.env. The namespace tests need root
# and skip, saying why, where namespaces cannot be created. Label: deploy.
find_package(SQLite3 REQUIRED)

# A participant that tries to read a deployment's traffic (security_test.cpp).
add_executable(dds_eavesdropper dds_eavesdropper.cpp)
target_link_libraries(dds_eavesdropper PRIVATE bikeofc_protocol nlohmann_json::nlohmann_json)

# runner_harness.cpp brings the domain leases, temporary directories and trial-row
# comparisons that the runner's own tests use.
add_executable(deploy_tests multihost_test.cpp security_test.cpp deployment_files_test.cpp
               deployment_harness.cpp network_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../runner/runner_harness.cpp)
target_include_directories(deploy_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../runner)
target_link_libraries(deploy_tests PRIVATE bikeofc_protocol bikeofc_storage bikeofc_spec
                      SQLite::SQLite3 nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(deploy_tests bikeofc bikeofc-coordinator bikeofc-worker dds_eavesdropper)
target_compile_definitions(deploy_tests PRIVATE
  BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
  BIKEOFC_TEST_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>"
  BIKEOFC_TEST_WORKER="$<TARGET_FILE:bikeofc-worker>"
  BIKEOFC_TEST_EAVESDROPPER="$<TARGET_FILE:dds_eavesdropper>"
  BIKEOFC_TEST_BUILD_DIR="${PROJECT_BINARY_DIR}"
  BIKEOFC_TEST_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
  BIKEOFC_TEST_NETNS_LAB="${CMAKE_CURRENT_SOURCE_DIR}/netns-lab"
  # runner_harness.cpp's own settings (its RunnerHarness is not used here).
  BIKEOFC_TEST_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  BIKEOFC_TEST_SCHEMAS="${PROJECT_SOURCE_DIR}/schemas")
# A test that cannot make its network lab reports SKIPPED, and ctest counts it so.
gtest_discover_tests(deploy_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS deploy TIMEOUT 120 COST 120
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# An outsider: built only from schemas/bikeofc.idl's generated types and the Cyclone C API
# (outsider_test.cpp in tests/runner).
find_package(CycloneDDS REQUIRED)
add_executable(dds_outsider dds_outsider.cpp)
target_link_libraries(dds_outsider PRIVATE bikeofc_idl CycloneDDS::ddsc nlohmann_json::nlohmann_json)

# A hostile participant, one attack per control-plane message kind
# (hostile_participant_test.cpp in tests/runner).
add_executable(dds_hostile dds_hostile.cpp)
target_link_libraries(dds_hostile PRIVATE bikeofc_protocol bikeofc_idl nlohmann_json::nlohmann_json)
