set(BIKEOFC_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/reference" CACHE PATH
    "Reference data for the tests (tests/reference: copies of the published data, see its README)")
if(NOT EXISTS "${BIKEOFC_TEST_DATA_DIR}/meijaard2007.json")
  message(FATAL_ERROR "Reference data not found in ${BIKEOFC_TEST_DATA_DIR}; set BIKEOFC_TEST_DATA_DIR")
endif()
find_package(nlohmann_json 3 REQUIRED)

foreach(part core cli spec storage runner deploy)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
