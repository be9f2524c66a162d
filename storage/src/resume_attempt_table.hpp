#pragma once
// The resume_attempts table (schemas/results.sql): coordinator starts in a row that resumed
// an adaptive experiment without getting through, for the crash-loop breaker. Statements
// only: ResultStore holds the transactions.

#include <cstdint>
#include <string>

#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

class ResumeAttemptTable {
 public:
  explicit ResumeAttemptTable(Connection& db) : db_(db) {}
  /// Counts one more attempt at `now` and returns the count, this one included (in the
  /// caller's transaction: the table is created first in a file made before it).
  std::int64_t count(std::int64_t experiment_id, const std::string& now);
  /// The count starts again from zero.
  void clear(std::int64_t experiment_id);

 private:
  Connection& db_;
};

}  // namespace bikeofc::storage::detail
