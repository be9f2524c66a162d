# libFuzzer targets (-DBIKEOFC_FUZZ=ON, clang): scripts/sanitize configures build-asan/ with them,
# scripts/fuzz builds and runs them there, beside the sanitized test suites.
# libFuzzer's coverage in the libraries the fuzzers exercise, and only there: the suites that
# link them run with the counters, which nothing reads outside a fuzzer.
foreach(fuzzed bikeofc_core_values bikeofc_analysis bikeofc_spec bikeofc_protocol)
  if(TARGET ${fuzzed})
    target_compile_options(${fuzzed} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()

add_executable(spec_fuzzer spec_fuzzer.cpp)
target_link_libraries(spec_fuzzer PRIVATE bikeofc::spec)
target_compile_options(spec_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(spec_fuzzer PRIVATE -fsanitize=fuzzer)

# The DDS message decoders (protocol/wire_decoding.hpp): Cyclone's receive path and from_wire.
add_executable(dds_message_fuzzer dds_message_fuzzer.cpp)
target_link_libraries(dds_message_fuzzer PRIVATE bikeofc::protocol)
target_compile_options(dds_message_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(dds_message_fuzzer PRIVATE -fsanitize=fuzzer)
