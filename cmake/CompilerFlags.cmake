# Warnings on, and no flag that changes floating-point results: reproducibility across
# workers depends on every worker running the same IEEE arithmetic (no -ffast-math,
# no FMA contraction that differs between builds).
add_compile_options(-Wall -Wextra -Wpedantic)
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
if(BIKEOFC_NATIVE)
  add_compile_options(-march=native)
endif()
if(BIKEOFC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
