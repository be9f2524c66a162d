#include "sqlite_connection.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "bikeofc/storage/database_waits.hpp"
#include "bikeofc/storage/storage_unavailable.hpp"

namespace bikeofc::storage {

std::string_view to_string(StorageProblem problem) {
  switch (problem) {
    case StorageProblem::disk_full:
      return "disk_full";
    case StorageProblem::io_error:
      return "io_error";
    case StorageProblem::read_only:
      return "read_only";
  }
  throw std::logic_error("StorageProblem out of range");
}

namespace {

using Clock = std::chrono::steady_clock;

/// The waits of the process, for database_waits().
struct WaitRegistry {
  std::mutex mutex;
  std::map<const detail::BusyWait*, Clock::time_point> current;
  std::int64_t waits = 0;
  double waited_seconds = 0.0;
  std::function<void(const std::string&)> observer;
};
WaitRegistry& registry() {
  static WaitRegistry instance;
  return instance;
}

void tell(const std::string& text) {
  std::function<void(const std::string&)> observer;
  {
    std::lock_guard lock(registry().mutex);
    observer = registry().observer;
  }
  if (observer) observer(text);
}

// This thread's wait hook (set_database_wait_hook), and whether it is running now.
thread_local std::function<void()> wait_hook;
thread_local bool in_wait_hook = false;

void run_wait_hook() {
  if (!wait_hook || in_wait_hook) return;
  in_wait_hook = true;
  try {
    wait_hook();
  } catch (...) {
    // Never through SQLite's C frames; the hook reports its own failures.
  }
  in_wait_hook = false;
}

long long whole_seconds(Clock::duration duration) {
  return std::chrono::duration_cast<std::chrono::seconds>(duration).count();
}

}  // namespace

DatabaseWaits database_waits() {
  WaitRegistry& r = registry();
  std::lock_guard lock(r.mutex);
  DatabaseWaits waits;
  waits.waits = r.waits;
  waits.waited_seconds = r.waited_seconds;
  const auto now = Clock::now();
  for (const auto& [wait, since] : r.current) {
    waits.waiting = true;
    waits.waiting_seconds =
        std::max(waits.waiting_seconds, std::chrono::duration<double>(now - since).count());
  }
  return waits;
}

void set_database_wait_hook(std::function<void()> hook) { wait_hook = std::move(hook); }

void set_database_wait_observer(std::function<void(const std::string&)> observer) {
  std::lock_guard lock(registry().mutex);
  registry().observer = std::move(observer);
}

}  // namespace bikeofc::storage

namespace bikeofc::storage::detail {

void BusyWait::end() {
  if (!waiting) return;
  waiting = false;
  const auto waited = Clock::now() - since;
  {
    WaitRegistry& r = registry();
    std::lock_guard lock(r.mutex);
    r.current.erase(this);
    r.waited_seconds += std::chrono::duration<double>(waited).count();
  }
  if (waited >= std::chrono::seconds(1)) {
    tell("the database '" + path + "' is free again after " +
         std::to_string(whole_seconds(waited)) + " s of waiting");
  }
}

namespace {

/// SQLite's busy handler: true (retry) after a back-off of 1 ms doubling to 250 ms, until the
/// wait reaches max_database_wait.
int wait_while_busy(void* context, int count) {
  auto& busy = *static_cast<BusyWait*>(context);
  const auto now = Clock::now();
  if (!busy.waiting) {
    busy.waiting = true;
    busy.since = now;
    busy.next_report = now + std::chrono::seconds(1);
    WaitRegistry& r = registry();
    std::lock_guard lock(r.mutex);
    r.current[&busy] = now;
    ++r.waits;
  }
  const auto waited = now - busy.since;
  if (waited >= max_database_wait) {
    tell("waiting for the database '" + busy.path + "': still locked by another process after " +
         std::to_string(whole_seconds(waited)) + " s; giving up");
    busy.end();
    return 0;
  }
  if (now >= busy.next_report) {
    tell("waiting for the database '" + busy.path + "': locked by another process for " +
         std::to_string(whole_seconds(waited)) +
         " s (a sqlite3 shell left open, a long "
         "CREATE INDEX?); waiting up to " +
         std::to_string(max_database_wait.count()) + " s");
    busy.next_report = now + std::chrono::seconds(5);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(std::min(1 << std::min(count, 8), 250)));
  run_wait_hook();
  return 1;
}

}  // namespace

void throw_sqlite_error(sqlite3* db, const std::string& what) {
  if (db == nullptr) throw std::runtime_error(what + ": out of memory");
  const std::string reason = sqlite3_errmsg(db);
  const char* name = sqlite3_db_filename(db, "main");
  const std::string file = name != nullptr && *name != '\0' ? name : "(in memory)";
  // The primary result code; the extended ones (SQLITE_IOERR_WRITE, ...) share its low byte.
  switch (sqlite3_extended_errcode(db) & 0xff) {
    case SQLITE_FULL:
      throw StorageUnavailable(StorageProblem::disk_full, what + ": the disk holding '" + file +
                                                              "' is full (SQLite: " + reason + ")");
    case SQLITE_IOERR:
    case SQLITE_CANTOPEN:
      throw StorageUnavailable(
          StorageProblem::io_error,
          what + ": I/O error on '" + file + "' or its -wal/-shm files (SQLite: " + reason + ")");
    case SQLITE_READONLY:
      throw StorageUnavailable(
          StorageProblem::read_only,
          what + ": '" + file + "' cannot be written (SQLite: " + reason + ")");
    default:
      throw std::runtime_error(what + ": " + reason);
  }
}

namespace {

[[noreturn]] void fail(sqlite3* db, const std::string& what) { throw_sqlite_error(db, what); }

}  // namespace

Statement::Statement(sqlite3* db, std::string_view sql, BusyWait* busy)
    : db_(db), sql_(sql), busy_(busy) {
  if (sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT,
                         &statement_, nullptr) != SQLITE_OK) {
    fail(db, "SQLite cannot prepare \"" + sql_ + "\"");
  }
}

Statement::~Statement() { sqlite3_finalize(statement_); }

void Statement::bind(int index, double value) {
  const int rc = std::isnan(value) ? sqlite3_bind_null(statement_, index)
                                   : sqlite3_bind_double(statement_, index, value);
  if (rc != SQLITE_OK) fail(db_, "SQLite bind");
}
void Statement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(statement_, index, value) != SQLITE_OK) fail(db_, "SQLite bind");
}
void Statement::bind(int index, std::string_view value) {
  if (sqlite3_bind_text(statement_, index, value.data(), static_cast<int>(value.size()),
                        SQLITE_TRANSIENT) != SQLITE_OK) {
    fail(db_, "SQLite bind");
  }
}
void Statement::bind_unowned(int index, std::string_view value) {
  if (sqlite3_bind_text(statement_, index, value.data(), static_cast<int>(value.size()),
                        SQLITE_STATIC) != SQLITE_OK) {
    fail(db_, "SQLite bind");
  }
}
void Statement::bind_null(int index) {
  if (sqlite3_bind_null(statement_, index) != SQLITE_OK) fail(db_, "SQLite bind");
}

bool Statement::step() {
  const int rc = sqlite3_step(statement_);
  if (busy_ != nullptr) busy_->end();
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, "SQLite error");
}

void Statement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

bool Statement::is_null(int column) const {
  return sqlite3_column_type(statement_, column) == SQLITE_NULL;
}
double Statement::column_double(int column) const {
  return is_null(column) ? std::numeric_limits<double>::quiet_NaN()
                         : sqlite3_column_double(statement_, column);
}
std::int64_t Statement::column_int64(int column) const {
  return sqlite3_column_int64(statement_, column);
}
std::string Statement::column_text(int column) const {
  const auto* text = sqlite3_column_text(statement_, column);
  if (text == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)));
}

Connection::Connection(const std::string& path, bool read_only) : path_(path) {
  const int flags =
      (read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
      SQLITE_OPEN_NOMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    std::string reason = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open result database '" + path + "': " + reason);
  }
  sqlite3_extended_result_codes(db_, 1);
  if (!read_only) {
    // Persistent WAL: the last connection to close leaves the -wal and -shm files in place
    // instead of deleting them, so that the next start (or reader) on a disk that filled
    // meanwhile finds them: creating the -shm needs space, and without it opening failed
    // with a disk I/O error (tests/storage/disk_full_matrix_test.cpp, start-up).
    int persist = 1;
    sqlite3_file_control(db_, "main", SQLITE_FCNTL_PERSIST_WAL, &persist);
  }
  // Another process's write lock is waited out (database_waits.hpp), not failed at once.
  busy_ = std::make_unique<BusyWait>();
  busy_->path = path;
  sqlite3_busy_handler(db_, wait_while_busy, busy_.get());
}

Connection::~Connection() {
  statements_.clear();  // finalize before close
  sqlite3_close(db_);
  if (busy_) busy_->end();
}

void Connection::execute_script(std::string_view sql) {
  char* message = nullptr;
  const std::string text(sql);
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &message);
  busy_->end();
  if (rc != SQLITE_OK) {
    sqlite3_free(message);  // the same text as sqlite3_errmsg
    fail(db_, "result database '" + path_ + "'");
  }
}

StatementUse Connection::cached(const std::string& sql) {
  auto it = statements_.find(sql);
  if (it == statements_.end()) {
    it = statements_.emplace(sql, std::make_unique<Statement>(db_, sql, busy_.get())).first;
  }
  return StatementUse(*it->second);
}

std::int64_t Connection::changes() const { return sqlite3_changes64(db_); }
std::int64_t Connection::last_insert_id() const { return sqlite3_last_insert_rowid(db_); }

void Connection::require_file_in_place() {
  int moved = 0;
  if (sqlite3_file_control(db_, "main", SQLITE_FCNTL_HAS_MOVED, &moved) == SQLITE_OK &&
      moved != 0) {
    throw StorageUnavailable(
        StorageProblem::read_only,
        "result database '" + path_ +
            "' was deleted or replaced since it was opened: it cannot be written (rows stored "
            "into it would be lost)");
  }
}

Transaction::Transaction(Connection& connection) : connection_(connection) {
  connection_.require_file_in_place();
  connection_.cached("BEGIN IMMEDIATE")->step();
}

Transaction::~Transaction() {
  // SQLite may have rolled the transaction back itself (e.g. after SQLITE_FULL); a second
  // ROLLBACK would only fail.
  if (open_ && sqlite3_get_autocommit(connection_.handle()) == 0) {
    try {
      connection_.cached("ROLLBACK")->step();
    } catch (...) {
      // Nothing better to do in a destructor; SQLite rolls back on close anyway.
    }
  }
}

void Transaction::commit() {
  connection_.cached("COMMIT")->step();
  open_ = false;
}

}  // namespace bikeofc::storage::detail
