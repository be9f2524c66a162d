# The SQLite result store, on real database files in per-test temporary directories.
find_package(SQLite3 REQUIRED)
file(GLOB BIKEOFC_STORAGE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(storage_tests ${BIKEOFC_STORAGE_TEST_SOURCES})
# SQLite directly too: the tests read the views as a user of the sqlite3 shell would.
target_link_libraries(storage_tests PRIVATE bikeofc_storage bikeofc::analysis SQLite::SQLite3 GTest::gtest_main)
# record_columns_test checks the store's private column mapping against the schema.
target_include_directories(storage_tests PRIVATE ${PROJECT_SOURCE_DIR}/storage/src)
# stored_thresholds.hpp: the threshold experiment the views' tests use too.
target_include_directories(storage_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
gtest_discover_tests(storage_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS storage)
# The frozen schema files of older versions, for the migration tests.
target_compile_definitions(storage_tests PRIVATE BIKEOFC_STORAGE_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}")
