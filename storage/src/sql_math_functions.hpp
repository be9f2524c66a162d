#pragma once
// The math functions the views of schemas/results.sql use (sqrt, ln, exp, power), for an
// SQLite built without its own (SQLITE_ENABLE_MATH_FUNCTIONS, 3.35+).

#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// Registers on `connection` each of them that its SQLite lacks. As SQLite's: NULL in, or
/// outside the domain, gives NULL.
void ensure_math_functions(Connection& connection);

}  // namespace bikeofc::storage::detail
