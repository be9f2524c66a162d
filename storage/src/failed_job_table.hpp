#pragma once
// The failed_jobs table (schemas/results.sql): jobs that failed for good, why results are
// missing. Its rows are FailedJob's field list (below) after their experiment_id. Statements
// only: ResultStore holds the transactions.

#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "bikeofc/core/record_fields.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::core {
template <>
struct RecordFields<storage::FailedJob> {
  using Record = storage::FailedJob;
  static constexpr std::tuple fields{
      RecordField{"point", &Record::point, "", "the sweep point of the job"},
      RecordField{"first_trial", &Record::first_trial, "", "its first trial (0: an analysis)"},
      RecordField{"count", &Record::count, "", "its results (trials, or 1: an analysis)"},
      RecordField{"error", &Record::error, "", "the last worker's error"},
      RecordField{"failed_at", &Record::failed_at, "", "when it failed for good (ISO 8601 UTC)"},
  };
};
static_assert(field_count<storage::FailedJob> == member_count<storage::FailedJob>(),
              "every member of FailedJob is listed");
}  // namespace bikeofc::core

namespace bikeofc::storage::detail {

/// A failed job's results stored since (a resumed run computed them), as its experiment's kind
/// `kind` counts them (StorageKind::failed_job_stored_sql): its trials in the job's range, or
/// its point's analysis (a failed analysis is first_trial 0, count 1). Of failed_jobs f.
std::string failed_job_stored_sql(const std::string& kind);

class FailedJobTable {
 public:
  explicit FailedJobTable(Connection& db) : db_(db) {}
  /// Records the job, replacing the row of an earlier failure of the same first trial.
  void insert(std::int64_t experiment_id, const FailedJob& job);
  /// The experiment's jobs whose results are still missing, by point and first trial.
  std::vector<FailedJob> missing(std::int64_t experiment_id);

 private:
  Connection& db_;
};

}  // namespace bikeofc::storage::detail
