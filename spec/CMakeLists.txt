# Experiment specs: parsing, validation with JSON-pointer errors, expansion into sweep points.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB BIKEOFC_SPEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bikeofc_spec STATIC ${BIKEOFC_SPEC_SOURCES})
add_library(bikeofc::spec ALIAS bikeofc_spec)
target_include_directories(bikeofc_spec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bikeofc_spec PUBLIC bikeofc::core_values bikeofc::analysis nlohmann_json::nlohmann_json)
set_target_properties(bikeofc_spec PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Each kind's computation and spec section (kinds/<kind>/spec/, docs/KINDS.md).
bikeofc_kind_layer(bikeofc_spec spec PUBLIC)

# schemas/experiment.schema.json is generated from core's parameter registry: the target
# `experiment_schema` rewrites it, and the test ExperimentSchemaIsGenerated (tests/spec) fails
# when the committed file differs from what the registry gives.
add_executable(generate_experiment_schema tools/generate_experiment_schema.cpp)
target_link_libraries(generate_experiment_schema PRIVATE bikeofc_spec)
add_custom_target(
  experiment_schema
  COMMAND generate_experiment_schema ${PROJECT_SOURCE_DIR}/schemas/experiment.schema.json
  COMMENT "Generating schemas/experiment.schema.json from the parameter registry"
  VERBATIM)
