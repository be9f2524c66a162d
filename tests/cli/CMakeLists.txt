# The command line's own commands: run as the user runs them, the real binary in a child
# process (the read-only ones on a database the tests make with the store), and the few
# pieces of the command line with logic of their own (the ETA's rate, name wrapping, series
# styles).
find_package(CLI11 REQUIRED)
add_executable(cli_tests command_line_test.cpp conventions_test.cpp eigen_command_test.cpp
                         point_options_test.cpp stored_results_test.cpp progress_rate_test.cpp
                         man_page_and_completion_test.cpp figure_test.cpp boundary_command_test.cpp
                         threshold_output_test.cpp numeric_options_test.cpp one_json_test.cpp
                         figure_layout_test.cpp check_command_test.cpp
                         experiment_states_output_test.cpp compare_kinds_test.cpp
                         ${PROJECT_SOURCE_DIR}/cli/commands/progress_rate.cpp)
# The tables, figures and axis labels from the command's own library (bikeofc_cli_results,
# compiled once, there); run's rate (progress_rate.cpp) from the executable's cli/commands/.
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/cli/commands)
target_link_libraries(cli_tests PRIVATE bikeofc_cli_results bikeofc_storage CLI11::CLI11 nlohmann_json::nlohmann_json
                                        GTest::gtest_main)
add_dependencies(cli_tests bikeofc bikeofc_man_and_completion bikeofc-coordinator bikeofc-worker)
target_compile_definitions(cli_tests PRIVATE BIKEOFC_TEST_CLI="$<TARGET_FILE:bikeofc>"
                                             BIKEOFC_TEST_COORDINATOR="$<TARGET_FILE:bikeofc-coordinator>"
                                             BIKEOFC_TEST_WORKER="$<TARGET_FILE:bikeofc-worker>"
                                             BIKEOFC_TEST_SCHEMAS="${PROJECT_SOURCE_DIR}/schemas"
                                             BIKEOFC_TEST_DATA_DIR="${BIKEOFC_TEST_DATA_DIR}"
                                             BIKEOFC_TEST_MAN_PAGE="${PROJECT_BINARY_DIR}/cli/bikeofc.1"
                                             BIKEOFC_TEST_BASH_COMPLETION="${PROJECT_BINARY_DIR}/cli/bikeofc.bash"
                                             BIKEOFC_TEST_ZSH_COMPLETION="${PROJECT_BINARY_DIR}/cli/_bikeofc")
# `cmake --install` puts the man page and the completions where man, bash and zsh look.
add_test(NAME CliInstallPutsTheManPageAndCompletionsInShare
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(CliInstallPutsTheManPageAndCompletionsInShare PROPERTIES LABELS cli TIMEOUT 120)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli TIMEOUT 60)
# docs/DATABASE.md's Python example on a database made by `bikeofc run` (DDS: the runner).
add_test(NAME DatabasePythonExampleReadsARun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/database_example_test.sh $<TARGET_FILE:bikeofc>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(DatabasePythonExampleReadsARun PROPERTIES LABELS "cli;runner" TIMEOUT 300)
# A point's trials in process (`bikeofc trial`, Python's bikeofc.trial): the batched kernel
# on threads, bit for bit the scalar trial.
add_executable(point_trials_tests point_trials_test.cpp)
target_link_libraries(point_trials_tests PRIVATE bikeofc_cli_results GTest::gtest_main)
gtest_discover_tests(point_trials_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli TIMEOUT 120)
