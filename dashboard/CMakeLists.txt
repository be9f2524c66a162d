# The live web dashboard: an HTTP server (cpp-httplib, Debian's compiled library, found with
# pkg-config: bookworm ships no CMake config for it) with JSON endpoints over a
# DashboardSource and one static page embedded in the binary. The sources (the database,
# the coordinator) are the command line's (cli/commands/dashboard_sources.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# The page, as a C++ string: edits of the HTML rebuild it. Each kind's view (its figure, table
# and progress: kinds/<kind>/report/<kind>_view.js, docs/KINDS.md) is spliced in where the page
# says /*@BIKEOFC_KIND_VIEWS@*/, in kinds/kinds.cmake's order.
set(BIKEOFC_DASHBOARD_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/src/dashboard_page.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BIKEOFC_DASHBOARD_PAGE})
file(READ ${BIKEOFC_DASHBOARD_PAGE} BIKEOFC_DASHBOARD_PAGE_TEXT)
set(BIKEOFC_KIND_VIEWS "")
foreach(kind IN LISTS BIKEOFC_KINDS)
  set(view ${PROJECT_SOURCE_DIR}/kinds/${kind}/report/${kind}_view.js)
  if(EXISTS ${view})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${view})
    file(READ ${view} text)
    string(APPEND BIKEOFC_KIND_VIEWS "${text}\n")
  endif()
endforeach()
string(REPLACE "/*@BIKEOFC_KIND_VIEWS@*/\n" "${BIKEOFC_KIND_VIEWS}" BIKEOFC_DASHBOARD_PAGE_TEXT
       "${BIKEOFC_DASHBOARD_PAGE_TEXT}")
configure_file(src/dashboard_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/dashboard_page.cpp @ONLY)

add_library(bikeofc_dashboard STATIC src/dashboard_server.cpp src/connection_guard.cpp src/request_checks.cpp src/tcp_bytes.cpp ${CMAKE_CURRENT_BINARY_DIR}/dashboard_page.cpp)
# tcp_bytes.cpp reads the kernel's tcp_info (linux/tcp.h, for tcpi_bytes_received), whose
# definitions clash with glibc's netinet/tcp.h that cpp-httplib includes: compiled on its own.
set_source_files_properties(src/tcp_bytes.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(bikeofc_dashboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bikeofc_dashboard PUBLIC nlohmann_json::nlohmann_json
                                        PRIVATE PkgConfig::CPP_HTTPLIB Threads::Threads)
