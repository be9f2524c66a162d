#pragma once
// The experiments table (schemas/results.sql): an experiment's row, its status, and its
// row as read back with its counts of results failed and retried and, of a threshold or
// boundary experiment, its progress. Statements only: ResultStore holds the transactions.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "bikeofc/core/record_fields.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// The columns of an experiments row that its INSERT writes (with the status 'accepting'):
/// what the experiment is, fixed from then on. Bound and read by its field list (below).
struct ExperimentColumns {
  std::string name;
  std::string spec_json;
  std::string spec_hash;
  std::string core_version;
  std::vector<std::string> axes;
  std::uint64_t seed = 0;
  std::optional<std::int64_t> trials_per_point;  // of a trials experiment only
  std::int64_t results_total = 0;
  std::string created_at;
  std::string updated_at;
  std::string kind;
};

/// What changes of an experiments row as it runs, with the counts of its failed jobs' results,
/// as ExperimentTable reads it (its field list below).
struct ExperimentState {
  std::int64_t id = 0;
  ExperimentStatus status = ExperimentStatus::queued;
  std::string status_message;
  std::int64_t results_done = 0;
  std::int64_t results_failed = 0;   // not a column: failed results still missing
  std::int64_t results_retried = 0;  // not a column: those a resumed run stored since
};

}  // namespace bikeofc::storage::detail

namespace bikeofc::core {
template <>
struct RecordFields<storage::detail::ExperimentColumns> {
  using Record = storage::detail::ExperimentColumns;
  static constexpr std::tuple fields{
      RecordField{"name", &Record::name, "", "the spec's name"},
      RecordField{"spec_json", &Record::spec_json, "", "the spec as submitted"},
      RecordField{"spec_hash", &Record::spec_hash, "", "its canonical form's FNV-1a hash"},
      RecordField{"core_version", &Record::core_version, "", "the core that computes it"},
      RecordField{"axes_json", &Record::axes, "", "the swept parameters, in expansion order"},
      RecordField{"seed", &Record::seed, "", "the experiment's seed (two's complement)"},
      RecordField{"trials_per_point", &Record::trials_per_point, "", "NULL but for trials"},
      RecordField{"results_total", &Record::results_total, "", "the results it asks for"},
      RecordField{"created_at", &Record::created_at, "", "ISO 8601 UTC"},
      RecordField{"updated_at", &Record::updated_at, "", "ISO 8601 UTC"},
      RecordField{"kind", &Record::kind, "", "spec::kind_name"},
  };
};
static_assert(field_count<storage::detail::ExperimentColumns> ==
                  member_count<storage::detail::ExperimentColumns>(),
              "every member of ExperimentColumns is listed");

template <>
struct RecordFields<storage::detail::ExperimentState> {
  using Record = storage::detail::ExperimentState;
  static constexpr std::tuple fields{
      RecordField{"id", &Record::id, "", "the experiment id"},
      RecordField{"status", &Record::status, "", "ExperimentStatus's name"},
      RecordField{"status_message", &Record::status_message, "", "why it has its status"},
      RecordField{"results_done", &Record::results_done, "", "the results stored"},
      RecordField{"results_failed", &Record::results_failed, "", "of failed jobs, missing"},
      RecordField{"results_retried", &Record::results_retried, "", "of failed jobs, stored since"},
  };
};
static_assert(field_count<storage::detail::ExperimentState> ==
                  member_count<storage::detail::ExperimentState>(),
              "every member of ExperimentState is listed");
}  // namespace bikeofc::core

namespace bikeofc::storage::detail {

/// An experiment status as experiments.status stores it: its name (to_string).
void bind_value(Statement& statement, int index, ExperimentStatus status);
void read_value(const Statement& statement, int column, ExperimentStatus& status);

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
