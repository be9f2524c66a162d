# Experiment specs: parsing, validation with JSON-pointer errors, expansion into sweep points.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB BIKEOFC_SPEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bikeofc_spec STATIC ${BIKEOFC_SPEC_SOURCES})
add_library(bikeofc::spec ALIAS bikeofc_spec)
target_include_directories(bikeofc_spec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bikeofc_spec PUBLIC bikeofc::core nlohmann_json::nlohmann_json)
set_target_properties(bikeofc_spec PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The spec layer checks every range itself; once the core defines core::validate(PointSpec)
# (the authoritative checks), its errors are reported too, mapped to the spec's pointers.
# Detected from the core's sources at configure time (core's source glob re-runs CMake when
# a file is added there).
set(_bikeofc_core_has_validate OFF)
file(GLOB _bikeofc_core_sources ${PROJECT_SOURCE_DIR}/core/src/*.cpp)
foreach(_source ${_bikeofc_core_sources})
  file(STRINGS ${_source} _hits REGEX "validate\\(const PointSpec&")
  if(_hits)
    set(_bikeofc_core_has_validate ON)
  endif()
endforeach()
if(_bikeofc_core_has_validate)
  target_compile_definitions(bikeofc_spec PRIVATE BIKEOFC_SPEC_USE_CORE_VALIDATE=1)
endif()
message(STATUS "bikeofc_spec: core::validate available: ${_bikeofc_core_has_validate}")
