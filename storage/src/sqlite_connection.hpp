#pragma once
// Thin RAII wrappers over the SQLite C API: a connection, prepared statements (bound by
// index, never by splicing values into SQL) and an immediate transaction.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>

struct sqlite3;
struct sqlite3_stmt;

namespace bikeofc::storage::detail {

/// Throws the connection's last error: StorageUnavailable for a full disk, an I/O error or a
/// read-only file (naming the file), std::runtime_error otherwise; `what` comes first.
[[noreturn]] void throw_sqlite_error(sqlite3* db, const std::string& what);

/// A connection's wait for another process's lock (its busy handler's state,
/// bikeofc/storage/database_waits.hpp).
struct BusyWait {
  std::string path;
  bool waiting = false;
  std::chrono::steady_clock::time_point since;
  std::chrono::steady_clock::time_point next_report;
  /// The wait, if any, is over (the statement returned).
  void end();
};

class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql, BusyWait* busy = nullptr);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based, as in SQLite.
  void bind(int index, double value);  // NaN is stored as NULL
  void bind(int index, std::int64_t value);
  void bind(int index, std::string_view value);
  /// Binds text that SQLite does not copy: `value` must stay unchanged until the statement's
  /// step is done (the storing path binds rows' strings this way, saving a copy per row).
  void bind_unowned(int index, std::string_view value);
  void bind_null(int index);
  /// Executes one step: true when a row is available. @throws std::runtime_error.
  bool step();
  /// Resets and clears the bindings, releasing any read snapshot.
  void reset();

  bool is_null(int column) const;
  double column_double(int column) const;  // NULL reads as NaN
  std::int64_t column_int64(int column) const;
  std::string column_text(int column) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
  std::string sql_;
  BusyWait* busy_;
};

/// Resets a cached statement when it goes out of scope (also on exceptions).
class StatementUse {
 public:
  explicit StatementUse(Statement& statement) : statement_(statement) {}
  ~StatementUse() { statement_.reset(); }
  StatementUse(const StatementUse&) = delete;
  StatementUse& operator=(const StatementUse&) = delete;
  Statement* operator->() { return &statement_; }
  Statement& operator*() { return statement_; }

 private:
  Statement& statement_;
};

class Connection {
 public:
  /// @throws std::runtime_error naming the path and SQLite's reason.
  Connection(const std::string& path, bool read_only);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  sqlite3* handle() { return db_; }
  /// Runs constant SQL text (pragmas, the embedded schema); never text with values in it.
  void execute_script(std::string_view sql);
  /// The prepared statement for `sql`, prepared once per connection and reused.
  StatementUse cached(const std::string& sql);
  /// SQLite writes on into a database file that was deleted or renamed while open, and the
  /// rows are lost with the last descriptor. @throws StorageUnavailable (read_only) if so.
  void require_file_in_place();
  std::int64_t changes() const;
  std::int64_t last_insert_id() const;
  const std::string& path() const { return path_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
  std::unique_ptr<BusyWait> busy_;  // the busy handler's state (its address is registered)
  std::unordered_map<std::string, std::unique_ptr<Statement>> statements_;
};

/// BEGIN IMMEDIATE ... COMMIT; rolls back unless commit() was called. Checks first that the
/// file is still in place (Connection::require_file_in_place).
class Transaction {
 public:
  explicit Transaction(Connection& connection);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& connection_;
  bool open_ = true;
};

}  // namespace bikeofc::storage::detail
