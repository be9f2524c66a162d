# The comparison statistics, against tabulated values and independent implementations; the
# threshold posterior and its coverage on a synthetic psychometric function.
file(GLOB BIKEOFC_ANALYSIS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(analysis_tests ${BIKEOFC_ANALYSIS_TEST_SOURCES})
target_link_libraries(analysis_tests PRIVATE bikeofc::analysis GTest::gtest_main)
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS analysis)
