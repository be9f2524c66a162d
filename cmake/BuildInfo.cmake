# The core version and the flags that shape floating-point results are recorded with
# every stored trial, so that results from different builds are never mixed unknowingly.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bikeofc_build_type_upper)
set(BIKEOFC_BUILD_FLAGS
    "${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bikeofc_build_type_upper}} -ffp-contract=off")
if(BIKEOFC_NATIVE)
  string(APPEND BIKEOFC_BUILD_FLAGS " -march=native")
endif()
string(STRIP "${BIKEOFC_BUILD_FLAGS}" BIKEOFC_BUILD_FLAGS)
string(REGEX REPLACE "  +" " " BIKEOFC_BUILD_FLAGS "${BIKEOFC_BUILD_FLAGS}")
