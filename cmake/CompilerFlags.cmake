# Warnings on, and no flag that changes floating-point results: reproducibility across
# workers depends on every worker running the same IEEE arithmetic (no -ffast-math,
# no FMA contraction that differs between builds).
add_compile_options(-Wall -Wextra -Wpedantic)
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
# At width 1 the lane code's masks are bools, and & and | are the masks' and and or (no
# short circuit, as at every other width); clang (scripts/sanitize, scripts/fuzz) warns of each.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 14)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-bitwise-instead-of-logical>)
endif()
if(BIKEOFC_NATIVE)
  add_compile_options(-march=native)
endif()
# The sanitizers' flags, for scripts/sanitize's build-asan/ (-DBIKEOFC_SANITIZE=ON) and the
# fuzzers (-DBIKEOFC_FUZZ=ON, which scripts/sanitize adds with clang): any undefined behaviour
# aborts, so that a test fails and a fuzzer counts it as a crash. libFuzzer's coverage is
# added to the libraries the fuzzers exercise (fuzz/CMakeLists.txt).
if(BIKEOFC_SANITIZE OR BIKEOFC_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
