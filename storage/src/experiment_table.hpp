#pragma once
// The experiments table (schemas/results.sql): an experiment's row, its status, and its
// row as read back with its counts of results failed and retried and, of a threshold or
// boundary experiment, its progress. Statements only: ResultStore holds the transactions.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// Adds newly stored rows (trials, blocks' trials or stability analyses) to
/// experiments.results_done, in the caller's transaction: cheaper than a per-row trigger.
void add_results_done(
    Connection& db, const std::vector<std::pair<std::int64_t, std::int64_t>>& added_by_experiment);

class ExperimentTable {
 public:
  ExperimentTable(Connection& db, std::int64_t schema_version)
      : db_(db), schema_version_(schema_version) {}

  /// Inserts the experiment's row with status accepting, created and updated `now`; its id.
  std::int64_t insert_accepting(const spec::ExperimentSpec& experiment,
                                std::string_view core_version, const std::string& now);
  /// Acknowledged: accepting becomes queued (updated_at stays the creation time).
  void mark_queued(std::int64_t id);
  /// The experiments left accepting, by id.
  std::vector<std::int64_t> accepting_ids();
  /// Deletes the experiment's row if it is accepting (its points deleted first).
  void delete_accepting(std::int64_t id);
  /// Sets the status, its message and updated_at; false for an unknown experiment.
  bool update_status(std::int64_t id, ExperimentStatus status, std::string_view message,
                     const std::string& now);
  /// Sets updated_at.
  void touch(std::int64_t id, const std::string& now);

  /// The rows with their stored status: every one by id, or one.
  std::vector<ExperimentRow> all();
  std::optional<ExperimentRow> find(std::int64_t id);
  /// The newest row of the spec hash and core version but an accepting one.
  std::optional<ExperimentRow> latest_with_hash(std::string_view spec_hash,
                                                std::string_view core_version);
  /// The newest resumable row (is_resumable) of the spec hash and core version.
  std::optional<ExperimentRow> unfinished_with_hash(std::string_view spec_hash,
                                                    std::string_view core_version);

 private:
  // An experiment row from a statement of experiment_columns(), with its adaptive progress.
  ExperimentRow read(StatementUse& row, bool with_progress = true);
  void read_adaptive_progress(ExperimentRow& row);

  Connection& db_;
  std::int64_t schema_version_;
};

}  // namespace bikeofc::storage::detail
