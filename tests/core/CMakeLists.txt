# One executable for the core's unit tests; every *_test.cpp here is part of it.
file(GLOB BIKEOFC_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(core_tests ${BIKEOFC_CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE bikeofc::core GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(core_tests PRIVATE BIKEOFC_TEST_DATA_DIR="${BIKEOFC_TEST_DATA_DIR}")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
