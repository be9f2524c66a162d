# At -O1 where the other tests' code is at -O0 (tests/CMakeLists.txt): core's tests instantiate
# the lane kernel and Eigen's decompositions in their own code and run trials with them.
add_compile_options($<$<CONFIG:Release>:-O1>)
# One executable for the core's unit tests; every *_test.cpp here is part of it.
file(GLOB BIKEOFC_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(core_tests ${BIKEOFC_CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE bikeofc::core GTest::gtest_main nlohmann_json::nlohmann_json)
# The core's unit tests also test its internal parts (core/src/*.hpp), which the services and
# the CLI do not see.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(core_tests PRIVATE BIKEOFC_TEST_DATA_DIR="${BIKEOFC_TEST_DATA_DIR}")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# The core version follows every edit of core's sources (item 6 of issue 11).
add_test(NAME CoreSourceHash.FollowsEveryEditOfTheSources
         COMMAND ${CMAKE_COMMAND} -DPROJECT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/core-source-hash-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/core_source_hash_test.cmake)
set_tests_properties(CoreSourceHash.FollowsEveryEditOfTheSources PROPERTIES LABELS core TIMEOUT 60)

# The AVX kernels share no out-of-line code with the portable path (issue 13 item 3).
if(TARGET bikeofc_core_lane_isas)
  add_test(NAME CoreLaneIsas.ObjectsShareNoCodeWithThePortablePath
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                   "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:bikeofc_core_lane_isas>,|>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_lane_isa_objects.cmake)
  set_tests_properties(CoreLaneIsas.ObjectsShareNoCodeWithThePortablePath
                       PROPERTIES LABELS core TIMEOUT 60)
endif()
