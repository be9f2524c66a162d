# The SQLite result database (schemas/results.sql).
find_package(SQLite3 REQUIRED)

# schemas/results.sql is embedded at build time as a raw string literal, so the DDL exists
# once, in the file that people read.
set(BIKEOFC_RESULTS_SQL ${PROJECT_SOURCE_DIR}/schemas/results.sql)
set(BIKEOFC_RESULTS_SQL_CPP ${CMAKE_CURRENT_BINARY_DIR}/results_schema_sql.cpp)
add_custom_command(
  OUTPUT ${BIKEOFC_RESULTS_SQL_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${BIKEOFC_RESULTS_SQL} -DOUTPUT=${BIKEOFC_RESULTS_SQL_CPP}
          -DNAME=kResultsSchemaSql -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${BIKEOFC_RESULTS_SQL} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding schemas/results.sql"
  VERBATIM)

file(GLOB BIKEOFC_STORAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bikeofc_storage STATIC ${BIKEOFC_STORAGE_SOURCES} ${BIKEOFC_RESULTS_SQL_CPP})
add_library(bikeofc::storage ALIAS bikeofc_storage)
target_include_directories(bikeofc_storage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bikeofc_storage PUBLIC bikeofc_spec PRIVATE SQLite::SQLite3)
# Each kind's stored rows (kinds/<kind>/storage/, docs/KINDS.md).
bikeofc_kind_layer(bikeofc_storage storage PRIVATE)
set_target_properties(bikeofc_storage PROPERTIES POSITION_INDEPENDENT_CODE ON)
