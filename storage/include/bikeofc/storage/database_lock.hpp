#pragma once
// One coordinator per result database: a coordinator holds a DatabaseLock on its database
// for its whole life. The lock is flock(2) on a side file, "<database>-coordinator.lock",
// not on the database itself: SQLite locks the database with POSIX record locks, which a
// process loses when it closes any descriptor of the file, and which NFS emulates flock
// with; a separate file keeps the two apart. The kernel releases the lock when the holder
// dies, however it dies; the file stays (deleting it would race with the next taker) and
// holds the last holder's host, pid and start time, for the message of the next one.

#include <optional>
#include <stdexcept>
#include <string>

namespace bikeofc::storage {

/// Who holds (or last held) a database's lock.
struct DatabaseLockHolder {
  std::string host;  // "?" when the file did not say
  std::string pid;
  std::string since;  // ISO 8601 UTC
};

/// Another coordinator holds the lock. what(): "database FILE is in use by the coordinator
/// on host H, pid P since T".
class DatabaseInUse : public std::runtime_error {
 public:
  DatabaseInUse(const std::string& database_path, DatabaseLockHolder holder);
  const DatabaseLockHolder& holder() const { return holder_; }

 private:
  DatabaseLockHolder holder_;
};

class DatabaseLock {
 public:
  /// The lock file of a database: database_path + "-coordinator.lock".
  static std::string lock_path_for(const std::string& database_path);

  /// Takes the lock without waiting and records this process in the lock file. The
  /// descriptor is close-on-exec, so processes the coordinator starts (workers) never hold
  /// it; a child made by fork() without exec shares it until it exits.
  /// @throws DatabaseInUse if another open of the lock file holds it (another process, or
  ///         another DatabaseLock in this one); std::invalid_argument for an empty path or
  ///         ":memory:"; std::runtime_error if the lock file cannot be created (naming it).
  explicit DatabaseLock(const std::string& database_path);
  /// Releases the lock (the process's death does too).
  ~DatabaseLock();
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

  const std::string& lock_path() const { return lock_path_; }

  /// Whether a coordinator holds the lock of this database now, without touching the lock
  /// (a probe that took it, even shared and for a moment, could make a coordinator starting
  /// then refuse to run): from the kernel's list of flock(2) locks, /proc/locks, matched
  /// by the lock file's device and inode. False when there is no lock file; nothing when the
  /// list cannot be read. Local locks only, which is where a coordinator of this database
  /// runs (SQLite's WAL mode needs every connection on one host).
  static std::optional<bool> held(const std::string& database_path);

 private:
  std::string lock_path_;
  int descriptor_ = -1;
};

}  // namespace bikeofc::storage
