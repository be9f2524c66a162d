# The product's command line: one file per subcommand, registered in main.cpp.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
file(GLOB BIKEOFC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bikeofc ${BIKEOFC_CLI_SOURCES})
target_link_libraries(bikeofc PRIVATE bikeofc::core bikeofc_spec bikeofc_storage bikeofc::analysis bikeofc_protocol CLI11::CLI11
                                      nlohmann_json::nlohmann_json Threads::Threads)
install(TARGETS bikeofc RUNTIME DESTINATION bin)
