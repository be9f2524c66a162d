#pragma once
// The error of bad usage or bad input, which the results library throws as the commands do:
// `bikeofc` exits with ExitCode::usage for it (commands/exit_codes.hpp), the Python module
// raises bikeofc.BadInput, a ValueError.

#include <stdexcept>

namespace bikeofc::cli {

/// Bad usage or bad input that CLI11 cannot catch (an option combination, an experiment id
/// that does not exist): ExitCode::usage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace bikeofc::cli
