# libFuzzer targets (scripts/fuzz builds them with clang into build-fuzz/, -DBIKEOFC_FUZZ=ON).
add_executable(spec_fuzzer spec_fuzzer.cpp)
target_link_libraries(spec_fuzzer PRIVATE bikeofc::spec)
target_link_options(spec_fuzzer PRIVATE -fsanitize=fuzzer)
