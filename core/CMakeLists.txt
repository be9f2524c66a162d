# The science: pure, deterministic, no I/O; depends on Eigen and xsimd (both header-only).
# xsimd's own CMake target asks for xtl, which the header-only use here does not need.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)
configure_file(src/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
file(GLOB BIKEOFC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE BIKEOFC_CORE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*
     ${CMAKE_CURRENT_SOURCE_DIR}/include/*)
# The hash of core's sources, part of the core version (cmake/CoreSourceHash.cmake).
set(BIKEOFC_CORE_HASH_FILE ${CMAKE_CURRENT_BINARY_DIR}/core_source_hash.cpp)
add_custom_command(
  OUTPUT ${BIKEOFC_CORE_HASH_FILE}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${BIKEOFC_CORE_HASH_FILE}
          -P ${PROJECT_SOURCE_DIR}/cmake/CoreSourceHash.cmake
  DEPENDS ${BIKEOFC_CORE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt
          ${PROJECT_SOURCE_DIR}/cmake/CoreSourceHash.cmake
  COMMENT "Hashing core's sources for the core version")
add_library(bikeofc_core STATIC ${BIKEOFC_CORE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
            ${BIKEOFC_CORE_HASH_FILE})
add_library(bikeofc::core ALIAS bikeofc_core)
target_include_directories(bikeofc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bikeofc_core PUBLIC Eigen3::Eigen)
target_include_directories(bikeofc_core SYSTEM PUBLIC ${XSIMD_INCLUDE_DIR})
set_target_properties(bikeofc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
