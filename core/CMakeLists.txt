# The science: pure, deterministic, no I/O; depends on Eigen only.
configure_file(src/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
file(GLOB BIKEOFC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bikeofc_core STATIC ${BIKEOFC_CORE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_library(bikeofc::core ALIAS bikeofc_core)
target_include_directories(bikeofc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bikeofc_core PUBLIC Eigen3::Eigen)
set_target_properties(bikeofc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
