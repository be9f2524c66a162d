// BIKEOFC_CHECK's failure path (check.hpp), out of line so that checks cost a branch.

#include "bikeofc/core/check.hpp"

namespace bikeofc::core::detail {

void throw_internal_error(const char* condition, const std::string& message, const char* file,
                          int line) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) +
                      ": internal error: " + message + " (" + condition + " is false)");
}

}  // namespace bikeofc::core::detail
