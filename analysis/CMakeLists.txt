# Statistics of stored results: paired and unpaired comparisons of two sweep points, and the
# psychometric posterior and Psi placement of threshold experiments. Pure C++, no dependencies.
file(GLOB BIKEOFC_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bikeofc_analysis STATIC ${BIKEOFC_ANALYSIS_SOURCES})
add_library(bikeofc::analysis ALIAS bikeofc_analysis)
target_include_directories(bikeofc_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
