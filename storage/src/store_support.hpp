#pragma once
// What the result store's tables share (result_store.cpp and the *_table.cpp files): the time
// a row is stored at, the wording of a write that failed, SQL text made of placeholders, and
// the schema versions that changed what a table is read as.

#include <cstddef>
#include <cstdint>
#include <string>

#include "bikeofc/storage/storage_unavailable.hpp"

namespace bikeofc::storage::detail {

// The schema version that added trials.balance_metric and its aggregates.
inline constexpr std::int64_t kBalanceMetricSchemaVersion = 11;
// The schema version that added trial_blocks ("store": "summary").
inline constexpr std::int64_t kTrialBlocksSchemaVersion = 12;
// The schema version that moved the trials into trial_rows, `trials` becoming their view.
inline constexpr std::int64_t kTrialRowsSchemaVersion = 13;

/// ISO 8601 UTC with milliseconds, e.g. 2026-01-31T12:00:00.123Z.
std::string utc_now();

/// Runs `body`; a StorageUnavailable from it is thrown again with `what` in front, so that the
/// message says what was not stored.
template <typename Body>
auto saying_what_failed(const std::string& what, Body&& body) {
  try {
    return body();
  } catch (const StorageUnavailable& error) {
    throw StorageUnavailable(error.problem(), what + ": " + error.what());
  }
}

/// The names in a comma-separated column list.
std::size_t column_count(const std::string& columns);

/// "?, ?, ..." with `count` placeholders.
std::string placeholders(std::size_t count);

/// "INSERT INTO table (columns) VALUES (?, ...), ... `tail`" with `rows` rows of `columns`.
std::string multi_row_insert(const std::string& head, std::size_t columns, std::size_t rows,
                             const char* tail);

/// Rows per INSERT statement on the storing path: one statement of many VALUES rows costs
/// less per row than a statement per row (fewer steps, binds and resets, one B-tree
/// cursor; bench/fleet_bench, README "What bounds a coordinator"). The environment variable
/// BIKEOFC_INSERT_ROWS (1 to 512) chooses another count, 1 being the one-row path of old,
/// for benchmarks that compare the two in one run; the stored rows are the same either way.
std::size_t rows_per_insert();

}  // namespace bikeofc::storage::detail
