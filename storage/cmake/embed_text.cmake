# cmake -DINPUT=file -DOUTPUT=file.cpp -DNAME=identifier -P embed_text.cmake
# Writes a .cpp defining `const std::string_view bikeofc::storage::detail::NAME` holding the
# bytes of INPUT, as a raw string literal. Rewrites OUTPUT only when it changes.
file(READ "${INPUT}" content)
set(delimiter "bikeofc_embed")
string(FIND "${content}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )${delimiter}\"")
endif()
set(generated "// Generated from ${INPUT} by storage/cmake/embed_text.cmake: edit that file, not this.
#include <string_view>

namespace bikeofc::storage::detail {
extern const std::string_view ${NAME};
const std::string_view ${NAME} = R\"${delimiter}(${content})${delimiter}\";
}  // namespace bikeofc::storage::detail
")
file(WRITE "${OUTPUT}.tmp" "${generated}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
