# The command line's own commands that need no runner (no DDS, no database): run as the
# user runs them, the real binary in a child process.
add_executable(cli_tests command_line_test.cpp conventions_test.cpp eigen_command_test.cpp
                         point_options_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(cli_tests bikeofc)
target_compile_definitions(cli_tests PRIVATE BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
                                             BIKEOFC_TEST_DATA_DIR="${BIKEOFC_TEST_DATA_DIR}")
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli TIMEOUT 60)
