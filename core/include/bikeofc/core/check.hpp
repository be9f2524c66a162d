#pragma once
// Broken invariants: a programmer's mistake (a matrix of the wrong size, a setter given a
// value its caller should have checked), never bad input. Bad input is a FieldError
// (point_spec.hpp) or the caller's own error type, reported with the field and its range;
// an InternalError says that the program, not the spec, is wrong.

#include <stdexcept>
#include <string>

namespace bikeofc::core {

/// Thrown by BIKEOFC_CHECK. A std::logic_error, so that no handler of bad input (which catch
/// std::invalid_argument) takes it for a bad spec.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] void throw_internal_error(const char* condition, const std::string& message,
                                       const char* file, int line);
}  // namespace detail

}  // namespace bikeofc::core

/// Throws core::InternalError("<file>:<line>: internal error: <message> (<condition> is false)")
/// unless `condition` holds. For invariants only; never for user input.
#define BIKEOFC_CHECK(condition, message)                                                       \
  do {                                                                                          \
    if (!(condition))                                                                           \
      ::bikeofc::core::detail::throw_internal_error(#condition, (message), __FILE__, __LINE__); \
  } while (false)
