# The runner: job planning, scheduling and the protocol in process, then the acceptance
# tests that start the real binaries (coordinator, workers, bikeofc) on loopback DDS, each
# test on its own DDS domain and in its own temporary directory (runner_harness.hpp).
find_package(SQLite3 REQUIRED)

# An outsider that forges results (forged_results_test.cpp), from the message types alone.
add_executable(result_forger result_forger.cpp)
target_link_libraries(result_forger PRIVATE bikeofc_protocol nlohmann_json::nlohmann_json)

# One runner test executable: its sources plus the harness, the real binaries it starts
# and the helper programs of HELPERS (NAME=target: the path as BIKEOFC_TEST_<NAME>),
# discovered by ctest with LABELS and a per-test TIMEOUT.
function(bikeofc_runner_tests name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "SOURCES;LABELS;HELPERS")
  add_executable(${name} ${arg_SOURCES} runner_harness.cpp)
  target_link_libraries(${name} PRIVATE bikeofc_coordinator bikeofc_protocol bikeofc_storage bikeofc_spec
                        SQLite::SQLite3 nlohmann_json::nlohmann_json GTest::gtest_main)
  add_dependencies(${name} bikeofc bikeofc-coordinator bikeofc-worker)
  set(helper_definitions)
  foreach(helper ${arg_HELPERS})
    string(REPLACE "=" ";" pair "${helper}")
    list(GET pair 0 variable)
    list(GET pair 1 target)
    add_dependencies(${name} ${target})
    list(APPEND helper_definitions "BIKEOFC_TEST_${variable}=\"$<TARGET_FILE:${target}>\"")
  endforeach()
  target_compile_definitions(${name} PRIVATE
    BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
    BIKEOFC_TEST_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>"
    BIKEOFC_TEST_WORKER="$<TARGET_FILE:bikeofc-worker>"
    BIKEOFC_TEST_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
    BIKEOFC_TEST_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
    BIKEOFC_TEST_SCHEMAS="${PROJECT_SOURCE_DIR}/schemas"
    BIKEOFC_TEST_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
    ${helper_definitions})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS
                       PROPERTIES TIMEOUT ${arg_TIMEOUT} COST ${arg_TIMEOUT})
  # The labels are set by a ctest script of ours, run after the discovered tests are added: a
  # list of labels does not pass through PROPERTIES (its expansions split "runner;integrity"
  # into the label runner and a property named integrity).
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${label_script}
       "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${arg_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
endfunction()

# The coordinator's parts without DDS or processes (also run under the sanitizers).
add_executable(coordinator_tests job_plan_test.cpp job_scheduler_test.cpp result_buffer_test.cpp
               threshold_rounds_test.cpp worker_roster_test.cpp wire_decoding_test.cpp)
target_link_libraries(coordinator_tests PRIVATE bikeofc_coordinator GTest::gtest_main)
gtest_discover_tests(coordinator_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS coordinator TIMEOUT 60)

bikeofc_runner_tests(runner_tests LABELS runner TIMEOUT 300
  SOURCES protocol_test.cpp runner_test.cpp reproduction_test.cpp stability_runner_test.cpp
          shipped_specs_golden_test.cpp compare_test.cpp threshold_runner_test.cpp
          boundary_runner_test.cpp lane_isa_runner_test.cpp fair_share_test.cpp
          experiment_states_runner_test.cpp)

# The runner's integrity under faults and adversaries (issue 10): hung threads, kill storms,
# forged results, a full disk, a million-point spec. Longer than the others.
bikeofc_runner_tests(runner_integrity_tests LABELS runner integrity TIMEOUT 400 HELPERS FORGER=result_forger
  SOURCES integrity_test.cpp forged_results_test.cpp disk_full_test.cpp large_spec_test.cpp
          crash_loop_test.cpp adaptive_admission_test.cpp database_busy_test.cpp memory_cgroup.cpp)

# "store": "summary" end to end (issue 31): the same results as trial rows on the shipped
# specs, and a kill storm.
bikeofc_runner_tests(summary_store_tests LABELS runner summary TIMEOUT 400
  SOURCES summary_store_test.cpp)

# Deployments (issue 10): how a process finds its deployment, private runs, one coordinator
# per deployment, what an outsider on the domain sees, and what a hostile participant's
# forged control messages cannot change (hostile_participant_test.cpp), and the warning of
# a service started without a network configuration (service_warning_test.cpp).
bikeofc_runner_tests(deployment_tests LABELS runner TIMEOUT 120
  HELPERS OUTSIDER=dds_outsider HOSTILE=dds_hostile
  SOURCES deployment_resolution_test.cpp private_run_test.cpp coordinator_presence_test.cpp
          hostile_participant_test.cpp service_warning_test.cpp)

# Ctrl-C as a terminal sends it (issue 28): SIGINT to the run's whole process group.
bikeofc_runner_tests(interrupt_tests LABELS runner signals TIMEOUT 180
  SOURCES interrupt_test.cpp)
