# The science: pure, deterministic, no I/O; depends on Eigen and xsimd (both header-only).
# xsimd's own CMake target asks for xtl, which the header-only use here does not need.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)
configure_file(src/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
# The models and analyses in src/, the one trial loop over SIMD lanes in src/lanes/ (its
# per-instruction-set units in src/lanes/isa/ are the object library below).
file(GLOB BIKEOFC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/lanes/*.cpp)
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
# Core's values: the parameter registry, the point and controller specs and their checks, the
# trial summaries' statistics and the benchmark bicycle's parameters. Spec
# and protocol need these and nothing of the simulation, so the fuzzers (scripts/fuzz) and
# what links only spec or protocol compile no model, analysis or trial loop.
set(BIKEOFC_CORE_VALUE_SOURCES check.cpp controller_spec.cpp enum_names.cpp meijaard_benchmark.cpp
                               number_text.cpp parameter_registry.cpp pd_rider.cpp point_spec.cpp
                               trial_summary.cpp)
list(TRANSFORM BIKEOFC_CORE_VALUE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/)
list(REMOVE_ITEM BIKEOFC_CORE_SOURCES ${BIKEOFC_CORE_VALUE_SOURCES})
add_library(bikeofc_core_values STATIC ${BIKEOFC_CORE_VALUE_SOURCES})
add_library(bikeofc::core_values ALIAS bikeofc_core_values)
target_include_directories(bikeofc_core_values
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                  $<INSTALL_INTERFACE:include>)
target_link_libraries(bikeofc_core_values PUBLIC Eigen3::Eigen)
set_target_properties(bikeofc_core_values PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                     EXPORT_NAME core_values)

# The models, analyses and the trial loop, over core's values, and the core version and build
# flags (which name the trial loop's lanes).
add_library(bikeofc_core STATIC ${BIKEOFC_CORE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
            ${BIKEOFC_CORE_HASH_FILE})
add_library(bikeofc::core ALIAS bikeofc_core)
# Batches of 16, not the other libraries' 32: GCC at -O3 took longer for the simulation's code in
# one batch than in two (core's objects: 153 s of CPU, against 132 s and 143 s in two clean
# builds), and the two are compiled side by side.
set_target_properties(bikeofc_core PROPERTIES UNITY_BUILD_BATCH_SIZE 16)
target_link_libraries(bikeofc_core PUBLIC bikeofc_core_values)
# xsimd is found in the system's include path by an installed core's users (Debian's
# /usr/include), so only the build names its directory.
target_include_directories(bikeofc_core SYSTEM PUBLIC $<BUILD_INTERFACE:${XSIMD_INCLUDE_DIR}>)
set_target_properties(bikeofc_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
# GCC 12 reports, in the flattened batched-trial kernel (src/lanes/batched_trial_kernel.hpp),
# the payload of its std::optional lanes and the deliberately undefined registers of the
# AVX-512 intrinsics as maybe used uninitialized: false positives of the inlined code.
set(BIKEOFC_LANE_KERNEL_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
set_source_files_properties(src/lanes/batched_trial.cpp PROPERTIES COMPILE_OPTIONS
                                                                   "${BIKEOFC_LANE_KERNEL_OPTIONS}")

# The batched trial's AVX2 and AVX-512 kernels (src/lanes/lane_isas.hpp), each compiled with its
# instruction set (never -mfma) and called only on a CPU that has it: in the portable x86-64
# build, whose baseline is SSE2. An object library, so that a test can read their symbols
# (tests/core/check_lane_isa_objects.cmake).
# Not in a sanitizer build (scripts/sanitize, scripts/fuzz): instrumented, the AVX units'
# flattened kernels each took over a quarter of an hour to compile; their code is the same
# template as the SSE2 kernel, which those builds check.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bikeofc_core_build_type)
set(_bikeofc_core_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bikeofc_core_build_type}}")
if(BIKEOFC_SANITIZE OR BIKEOFC_FUZZ OR _bikeofc_core_flags MATCHES "-fsanitize")
  set(BIKEOFC_LANE_DISPATCH_BUILD OFF)
else()
  set(BIKEOFC_LANE_DISPATCH_BUILD ON)
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT BIKEOFC_NATIVE
   AND BIKEOFC_LANE_DISPATCH_BUILD)
  add_library(bikeofc_core_lane_isas OBJECT src/lanes/isa/batched_trial_avx2.cpp
                                            src/lanes/isa/batched_trial_avx512.cpp)
  target_link_libraries(bikeofc_core_lane_isas PRIVATE Eigen3::Eigen)
  target_include_directories(bikeofc_core_lane_isas PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_include_directories(bikeofc_core_lane_isas SYSTEM PRIVATE ${XSIMD_INCLUDE_DIR})
  set_target_properties(bikeofc_core_lane_isas PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set_source_files_properties(
    src/lanes/isa/batched_trial_avx2.cpp PROPERTIES COMPILE_OPTIONS
                                              "-mavx2;${BIKEOFC_LANE_KERNEL_OPTIONS}")
  set_source_files_properties(
    src/lanes/isa/batched_trial_avx512.cpp PROPERTIES COMPILE_OPTIONS
                                                "-mavx512f;-mavx512dq;${BIKEOFC_LANE_KERNEL_OPTIONS}")
  target_sources(bikeofc_core PRIVATE $<TARGET_OBJECTS:bikeofc_core_lane_isas>)
  target_compile_definitions(bikeofc_core PRIVATE BIKEOFC_LANE_DISPATCH=1)
endif()
