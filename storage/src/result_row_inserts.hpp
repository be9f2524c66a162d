#pragma once
// The storing path of result rows (trial rows, stability analyses): a batch in one
// transaction, runs of rows in multi-row INSERTs, each row's provenance bound beside it, and
// the rows newly stored counted into their experiments' results_done.

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "experiment_table.hpp"
#include "result_provenance.hpp"
#include "sqlite_connection.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {

/// The INSERT statements of one result table: for one row, and for rows_per_insert() rows.
struct InsertSql {
  std::string one_row;
  std::string many_rows;
  std::size_t rows = 1;  // of many_rows
};

/// The statements for rows_per_insert() rows per INSERT, made once per count (any thread's
/// stores) by make_sql(rows) into `made`.
template <class MakeSql>
const InsertSql& inserts(std::map<std::size_t, InsertSql>& made, MakeSql make_sql) {
  static std::mutex mutex;
  const std::size_t rows = rows_per_insert();
  std::lock_guard lock(mutex);
  auto it = made.find(rows);
  if (it == made.end()) it = made.emplace(rows, InsertSql{make_sql(1), make_sql(rows), rows}).first;
  return it->second;  // std::map: stays where it is as others are added
}

/// Stores a batch of result rows (StoredTrial or StoredStability) in one transaction with
/// `sql`: `bind_record` binds a row's key and record columns from `index` on, then
/// `bind_provenance` its provenance columns (ProvenanceColumns, or TrialProvenanceIds made by
/// `make_provenance` from the connection and the batch's stored_at); a row already stored is
/// ignored (the statements' ON CONFLICT). Runs of sql.rows rows of one experiment go in one
/// statement, the rest one by one, in the batch's order (so rowids are as row-by-row inserts
/// give them). The rows newly stored are added to their experiments' results_done. `batch`
/// names the batch ("3 trials") and `name_row` a row, for the errors.
template <class Row, class BindRecord, class MakeProvenance, class NameRow>
std::int64_t insert_results(Connection& db, std::span<const Row> rows, const InsertSql& sql,
                            const std::string& batch, BindRecord bind_record,
                            MakeProvenance make_provenance, NameRow name_row) {
  if (rows.empty()) return 0;
  const std::string now = utc_now();
  std::int64_t stored = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> new_rows;  // (experiment, rows stored)
  // The strings outlive each step (the rows and `now` are the caller's), so SQLite need
  // not copy them; the one-row path of old (sql.rows 1, kept for benchmarks) copies them.
  // A trial's provenance row is inserted as its row is bound, in the batch's transaction.
  auto bind_provenance = make_provenance(db, ProvenanceColumns{now, sql.rows == 1});
  const auto bind_row = [&](Statement& insert, int& index, const Row& row) {
    bind_record(insert, index, row);
    bind_provenance(insert, index, row);
  };
  const auto count = [&](std::int64_t experiment_id, std::int64_t added) {
    stored += added;
    if (added == 0) return;
    // Batches are usually of one experiment: count runs of the same id.
    if (new_rows.empty() || new_rows.back().first != experiment_id) {
      new_rows.emplace_back(experiment_id, 0);
    }
    new_rows.back().second += added;
  };
  return saying_what_failed("cannot store " + batch + " (nothing of the batch stored)", [&] {
    Transaction transaction(db);
    auto one = db.cached(sql.one_row);
    const auto insert_one = [&](const Row& row) {
      int index = 1;
      bind_row(*one, index, row);
      try {
        one->step();
      } catch (const StorageUnavailable&) {
        throw;  // saying_what_failed names the batch
      } catch (const std::runtime_error& error) {
        throw std::runtime_error("cannot store " + name_row(row) + ": " + error.what() +
                                 " (unknown experiment or point?); nothing of the batch stored");
      }
      count(row.experiment_id, db.changes());
      one->reset();
    };
    auto many = db.cached(sql.many_rows);  // the same statement as `one` when sql.rows is 1
    std::size_t next = 0;
    while (next < rows.size()) {
      // A run of sql.rows rows of one experiment, if there is one here.
      std::size_t end = next + 1;
      while (end < rows.size() && end - next < sql.rows &&
             rows[end].experiment_id == rows[next].experiment_id) {
        ++end;
      }
      if (sql.rows > 1 && end - next == sql.rows) {
        int index = 1;
        for (std::size_t i = next; i < end; ++i) bind_row(*many, index, rows[i]);
        bool failed = false;
        try {
          many->step();
        } catch (const StorageUnavailable&) {
          throw;
        } catch (const std::runtime_error&) {
          failed = true;  // the statement changed nothing: find the row one by one
        }
        many->reset();
        if (!failed) {
          count(rows[next].experiment_id, db.changes());
          next = end;
          continue;
        }
      }
      for (std::size_t i = next; i < end; ++i) insert_one(rows[i]);
      next = end;
    }
    add_results_done(db, new_rows);
    transaction.commit();
    return stored;
  });
}

}  // namespace bikeofc::storage::detail
