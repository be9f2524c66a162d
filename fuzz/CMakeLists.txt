# libFuzzer targets (scripts/fuzz builds them with clang into build-fuzz/, -DBIKEOFC_FUZZ=ON).
add_executable(spec_fuzzer spec_fuzzer.cpp)
target_link_libraries(spec_fuzzer PRIVATE bikeofc::spec)
target_link_options(spec_fuzzer PRIVATE -fsanitize=fuzzer)

# The DDS message decoders (protocol/wire_decoding.hpp): Cyclone's receive path and from_wire.
add_executable(dds_message_fuzzer dds_message_fuzzer.cpp)
target_link_libraries(dds_message_fuzzer PRIVATE bikeofc::protocol)
target_link_options(dds_message_fuzzer PRIVATE -fsanitize=fuzzer)
