# The dashboard (dashboard/, cli/dashboard_*): its server over a source written for the test,
# its endpoints served by the real `bikeofc dashboard` on a database made by the store (real
# HTTP requests on a free port), and the page in headless Chromium while `bikeofc run` runs a
# sweep (runner harness: own DDS domain, temp dir, children killed on any exit). The browser
# test skips, saying so, when chromium is not installed (scripts/setup installs it). And
# `bikeofc-coordinator --http 0` with a worker: workers, live rate, cancel.
find_package(PkgConfig REQUIRED)
find_package(SQLite3 REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_program(BIKEOFC_CHROMIUM NAMES chromium chromium-browser)
if(NOT BIKEOFC_CHROMIUM)
  set(BIKEOFC_CHROMIUM "")
endif()
add_executable(dashboard_tests dashboard_server_test.cpp dashboard_endpoints_test.cpp dashboard_security_test.cpp
                               dashboard_browser_test.cpp dashboard_coordinator_test.cpp dashboard_page_test.cpp
                               ${PROJECT_SOURCE_DIR}/tests/runner/runner_harness.cpp)
target_include_directories(dashboard_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runner ${PROJECT_SOURCE_DIR}/tests/cli)
# cpp-httplib includes <resolv.h>, whose macro _res would rename Eigen's parameters of that
# name in every later file of a batch that includes Eigen after it: each batch includes
# Eigen's core first, so that its parameters are read before the macro exists.
set_target_properties(dashboard_tests PROPERTIES UNITY_BUILD_CODE_BEFORE_INCLUDE "#include <Eigen/Core>")
target_link_libraries(dashboard_tests PRIVATE bikeofc_dashboard bikeofc_protocol bikeofc_storage bikeofc_spec bikeofc::core
                      SQLite::SQLite3 PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(dashboard_tests bikeofc bikeofc-coordinator bikeofc-worker)
target_compile_definitions(dashboard_tests PRIVATE
  BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
  BIKEOFC_TEST_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>"
  BIKEOFC_TEST_WORKER="$<TARGET_FILE:bikeofc-worker>"
  BIKEOFC_TEST_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  BIKEOFC_TEST_CHROMIUM="${BIKEOFC_CHROMIUM}"
  BIKEOFC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dashboard_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS dashboard TIMEOUT 120 COST 120)
