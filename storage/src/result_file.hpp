#pragma once
// Makes a newly opened connection a result database's: its pragmas, the views' math
// functions, and the schema (created, migrated, or checked readable as it is).

#include <cstdint>
#include <string>

#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// Prepares `connection` (opened on `path`) and returns the schema version the file is read
/// as. read_only: an older file is read as it is (migrating it would write), and nothing is
/// written. @throws std::runtime_error if this build cannot open the file (ResultStore's
/// constructor says which).
std::int64_t prepare_result_file(Connection& connection, const std::string& path, bool read_only);

}  // namespace bikeofc::storage::detail
