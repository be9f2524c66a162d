#pragma once
// Waiting for the database: another process holding a write transaction (an open `sqlite3`
// shell, a long CREATE INDEX) makes SQLite answer SQLITE_BUSY. Every connection of this
// process waits that out with a bounded back-off (1 ms doubling to 250 ms between tries, for
// at most max_database_wait in all per statement) instead of failing at once; only a lock
// held longer fails the statement (and so, for the coordinator, the experiment, which
// `bikeofc resume` continues). What is being waited for is visible meanwhile: the waits of
// the process (database_waits()) for status, and an observer (the coordinator's log) told
// when a wait passes a second and every 5 s after. A thread's wait hook runs between the
// tries, so that the thread's other work (the coordinator's requests) is not held up.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

namespace bikeofc::storage {

/// The longest one statement waits for another process's lock before it fails.
inline constexpr std::chrono::seconds max_database_wait{300};

struct DatabaseWaits {
  bool waiting = false;          // a statement of this process is waiting now
  double waiting_seconds = 0.0;  // for so long (the longest current wait)
  std::int64_t waits = 0;        // statements that had to wait, so far
  double waited_seconds = 0.0;   // in all, so far (finished waits)
};

DatabaseWaits database_waits();

/// Called on this thread between the back-off's tries (at most 250 ms apart) while one of its
/// statements waits for another process's lock, so that a service's loop goes on answering
/// meanwhile (the coordinator's status: "waiting for the database"). Never nested: a statement
/// that waits inside the hook just sleeps. The hook must not use the waiting connection
/// (SQLite's busy handler is not re-entrant), only connections of its own; what it throws is
/// dropped. For the calling thread only; empty: none.
void set_database_wait_hook(std::function<void()> hook);

/// Called (from the waiting thread) with a sentence such as "waiting for the database
/// 'x.db': locked by another process for 5 s" and, at the end of a long wait, how it ended.
/// Replaces the previous observer; empty: none.
void set_database_wait_observer(std::function<void(const std::string&)> observer);

}  // namespace bikeofc::storage
