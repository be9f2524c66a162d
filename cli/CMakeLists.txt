# The product's command line, in two folders of one purpose each:
# - report/: bikeofc_cli_results, what computes and formats results (the rows of `results`
#   and `compare`, the stability, threshold and boundary tables, the figures and their
#   captions, the point options and a point's trials). The commands, the dashboard's sources
#   and the Python module (python/) share it; position independent because the module is a
#   shared object.
# - commands/: the `bikeofc` executable, one file per subcommand registered in main.cpp, and
#   the plumbing only it uses (exit codes, completion, the dashboard's sources, the man pages).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
include(GNUInstallDirs)
set(BIKEOFC_CLI_REPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/report)
set(BIKEOFC_CLI_COMMANDS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/commands)
file(GLOB BIKEOFC_CLI_RESULTS_SOURCES CONFIGURE_DEPENDS ${BIKEOFC_CLI_REPORT_DIR}/*.cpp)
add_library(bikeofc_cli_results STATIC ${BIKEOFC_CLI_RESULTS_SOURCES})
target_include_directories(bikeofc_cli_results PUBLIC ${BIKEOFC_CLI_REPORT_DIR})
# Each kind's reports (kinds/<kind>/report/, docs/KINDS.md): their sources, and the generated
# bikeofc/kinds/report_kinds.hpp that includes each kind's ReportKind.
bikeofc_kind_layer(bikeofc_cli_results report PUBLIC)
target_link_libraries(bikeofc_cli_results PUBLIC bikeofc::core bikeofc_spec bikeofc_storage bikeofc::analysis
                                                 CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(bikeofc_cli_results bikeofc_analysis
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
file(GLOB BIKEOFC_CLI_SOURCES CONFIGURE_DEPENDS ${BIKEOFC_CLI_COMMANDS_DIR}/*.cpp)
add_executable(bikeofc ${BIKEOFC_CLI_SOURCES})
target_include_directories(bikeofc PRIVATE ${BIKEOFC_CLI_COMMANDS_DIR})
target_link_libraries(bikeofc PRIVATE bikeofc_cli_results bikeofc::core bikeofc_spec bikeofc_storage bikeofc::analysis bikeofc_protocol bikeofc_dashboard CLI11::CLI11
                                      nlohmann_json::nlohmann_json Threads::Threads)
install(TARGETS bikeofc RUNTIME DESTINATION bin)

# The man page (help2man, from `bikeofc --help` and `--version`) and the shell completions
# (`bikeofc completion bash|zsh`): generated from the binary at build time, so that they list
# what it does.
find_program(BIKEOFC_HELP2MAN help2man REQUIRED)  # scripts/setup installs it
set(BIKEOFC_MAN_PAGE ${CMAKE_CURRENT_BINARY_DIR}/bikeofc.1)
set(BIKEOFC_BASH_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/bikeofc.bash)
set(BIKEOFC_ZSH_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/_bikeofc)
add_custom_command(
  OUTPUT ${BIKEOFC_MAN_PAGE}
  COMMAND ${BIKEOFC_HELP2MAN} --no-info --no-discard-stderr
          --name "Monte-Carlo experiments on models of human bicycle balance control"
          --include ${BIKEOFC_CLI_COMMANDS_DIR}/bikeofc.h2m --output ${BIKEOFC_MAN_PAGE}
          $<TARGET_FILE:bikeofc>
  DEPENDS bikeofc ${BIKEOFC_CLI_COMMANDS_DIR}/bikeofc.h2m
  COMMENT "Generating the bikeofc man page"
  VERBATIM)
add_custom_command(
  OUTPUT ${BIKEOFC_BASH_COMPLETION} ${BIKEOFC_ZSH_COMPLETION}
  COMMAND sh -c "\"$1\" completion bash > \"$2\" && \"$1\" completion zsh > \"$3\"" sh
          $<TARGET_FILE:bikeofc> ${BIKEOFC_BASH_COMPLETION} ${BIKEOFC_ZSH_COMPLETION}
  DEPENDS bikeofc
  COMMENT "Generating the bikeofc shell completions"
  VERBATIM)
# A page per subcommand (bikeofc-run.1, ...: cli/commands/man_pages.cmake) and one per service.
set(BIKEOFC_COMMAND_PAGES ${CMAKE_CURRENT_BINARY_DIR}/man)
add_custom_command(
  OUTPUT ${BIKEOFC_COMMAND_PAGES}/stamp
  COMMAND ${CMAKE_COMMAND} -DBIKEOFC=$<TARGET_FILE:bikeofc> -DHELP2MAN=${BIKEOFC_HELP2MAN}
          -DINCLUDE=${BIKEOFC_CLI_COMMANDS_DIR}/bikeofc-command.h2m -DVERSION=${PROJECT_VERSION}
          -DOUT=${BIKEOFC_COMMAND_PAGES} -P ${BIKEOFC_CLI_COMMANDS_DIR}/man_pages.cmake
  DEPENDS bikeofc ${BIKEOFC_CLI_COMMANDS_DIR}/bikeofc-command.h2m ${BIKEOFC_CLI_COMMANDS_DIR}/man_pages.cmake
  COMMENT "Generating the man pages of the bikeofc commands"
  VERBATIM)
set(BIKEOFC_SERVICE_PAGES)
foreach(service coordinator worker)
  set(page ${CMAKE_CURRENT_BINARY_DIR}/bikeofc-${service}.1)
  add_custom_command(
    OUTPUT ${page}
    COMMAND ${BIKEOFC_HELP2MAN} --no-info --no-discard-stderr
            --name "the ${service} service of a bikeofc deployment"
            --include ${BIKEOFC_CLI_COMMANDS_DIR}/bikeofc-services.h2m --output ${page}
            $<TARGET_FILE:bikeofc-${service}>
    DEPENDS bikeofc-${service} ${BIKEOFC_CLI_COMMANDS_DIR}/bikeofc-services.h2m
    COMMENT "Generating the bikeofc-${service} man page"
    VERBATIM)
  list(APPEND BIKEOFC_SERVICE_PAGES ${page})
endforeach()
add_custom_target(bikeofc_man_and_completion ALL
                  DEPENDS ${BIKEOFC_MAN_PAGE} ${BIKEOFC_BASH_COMPLETION} ${BIKEOFC_ZSH_COMPLETION}
                          ${BIKEOFC_COMMAND_PAGES}/stamp ${BIKEOFC_SERVICE_PAGES})
install(FILES ${BIKEOFC_MAN_PAGE} ${BIKEOFC_SERVICE_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY ${BIKEOFC_COMMAND_PAGES}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
        FILES_MATCHING PATTERN "*.1")
install(FILES ${BIKEOFC_BASH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME bikeofc)
install(FILES ${BIKEOFC_ZSH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
