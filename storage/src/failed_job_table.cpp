// The failed_jobs table (failed_job_table.hpp).

#include "failed_job_table.hpp"

#include "bikeofc/kinds/storage_kinds.hpp"
#include "record_columns.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {

std::string failed_job_stored_sql(const std::string& kind) {
  std::string sql = "CASE " + kind;
  spec::for_each_kind([&]<class Kind>(std::type_identity<Kind>) {
    sql += " WHEN '" + std::string(Kind::kName) + "' THEN " +
           StorageKind<Kind>::failed_job_stored_sql();
  });
  return sql + " END";
}

void FailedJobTable::insert(std::int64_t experiment_id, const FailedJob& job) {
  static const std::string sql =
      "INSERT INTO failed_jobs (experiment_id" + column_names<FailedJob>() + ") VALUES (" +
      placeholders(1 + core::field_count<FailedJob>) +
      ") ON CONFLICT (experiment_id, point, first_trial) DO UPDATE SET " +
      excluded_assignments<FailedJob>({"point", "first_trial"});
  auto insert = db_.cached(sql);
  int index = 1;
  insert->bind(index++, experiment_id);
  bind_fields(*insert, index, job);
  insert->step();
}

std::vector<FailedJob> FailedJobTable::missing(std::int64_t experiment_id) {
  // A job whose results a resumed run has stored since is history, not a failure: left out.
  static const std::string sql =
      "SELECT " + column_list<FailedJob>("f.") +
      " FROM failed_jobs f JOIN experiments e ON e.id = f.experiment_id WHERE f.experiment_id = "
      "? AND f.count > " +
      failed_job_stored_sql("e.kind") + " ORDER BY f.point, f.first_trial";
  auto select = db_.cached(sql);
  select->bind(1, experiment_id);
  return read_rows<FailedJob>(*select);
}

}  // namespace bikeofc::storage::detail
