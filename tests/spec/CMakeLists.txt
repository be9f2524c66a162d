# The experiment-spec parser: errors and their pointers, expansion, point JSON, the schema.
file(GLOB BIKEOFC_SPEC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(spec_tests ${BIKEOFC_SPEC_TEST_SOURCES})
target_link_libraries(spec_tests PRIVATE bikeofc_spec GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(spec_tests PRIVATE
  BIKEOFC_SCHEMAS_DIR="${PROJECT_SOURCE_DIR}/schemas")
gtest_discover_tests(spec_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS spec)

# The committed JSON Schema is what the parameter registry gives (spec/tools/): CI fails on
# drift; `cmake --build build --target experiment_schema` regenerates it.
add_test(NAME ExperimentSchemaIsGenerated
         COMMAND generate_experiment_schema --check ${PROJECT_SOURCE_DIR}/schemas/experiment.schema.json)
set_tests_properties(ExperimentSchemaIsGenerated PROPERTIES LABELS spec)
