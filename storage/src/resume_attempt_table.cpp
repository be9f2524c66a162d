// The resume_attempts table (resume_attempt_table.hpp).

#include "resume_attempt_table.hpp"

namespace bikeofc::storage::detail {

std::int64_t ResumeAttemptTable::count(std::int64_t experiment_id, const std::string& now) {
  // A file made before the table was added to results.sql gets it now.
  db_.execute_script(
      "CREATE TABLE IF NOT EXISTS resume_attempts ("
      "experiment_id INTEGER PRIMARY KEY REFERENCES experiments (id) "
      "ON DELETE CASCADE, attempts INTEGER NOT NULL CHECK (attempts >= 1), "
      "last_at TEXT NOT NULL)");
  auto upsert = db_.cached(
      "INSERT INTO resume_attempts (experiment_id, attempts, last_at) "
      "VALUES (?, 1, ?) ON CONFLICT (experiment_id) DO UPDATE SET "
      "attempts = attempts + 1, last_at = excluded.last_at "
      "RETURNING attempts");
  upsert->bind(1, experiment_id);
  upsert->bind(2, now);
  std::int64_t attempts = 0;
  if (upsert->step()) attempts = upsert->column_int64(0);
  while (upsert->step()) {
  }
  return attempts;
}

void ResumeAttemptTable::clear(std::int64_t experiment_id) {
  auto remove = db_.cached("DELETE FROM resume_attempts WHERE experiment_id = ?");
  remove->bind(1, experiment_id);
  remove->step();
}

}  // namespace bikeofc::storage::detail
