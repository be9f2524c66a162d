// The trials and stability tables of schemas/results.sql have one column per field of the
// result records' field lists (core/record_fields.hpp), of the type the field's C++ type
// maps to, besides their key and provenance columns (the thresholds, boundaries and
// failed_jobs tables: one per field of their rows' lists, storage/src/*_table.hpp); and the rows
// those lists write are the rows written before the lists existed (skid_time NULL without a skid,
// the PD rider's continuous-time columns NULL for an OFC point).

#include "record_columns.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <type_traits>

#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial_result.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "boundary/storage/boundary_table.hpp"
#include "experiment_table.hpp"
#include "failed_job_table.hpp"
#include "storage_test_support.hpp"
#include "threshold/storage/threshold_table.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::query_text;

class RecordColumnsTest : public testing::Test {
 protected:
  testing_support::TemporaryDirectory directory_;
  std::string path_ = (directory_.path() / "results.db").string();

  // name -> declared type of each column of `table`, in a new database.
  std::map<std::string, std::string> columns(const std::string& table) {
    { ResultStore store(path_); }
    std::map<std::string, std::string> out;
    const std::string names =
        query_text(path_, "SELECT group_concat(name || ':' || type, ',') FROM pragma_table_info('" +
                              table + "')");
    std::size_t begin = 0;
    while (begin < names.size()) {
      std::size_t end = names.find(',', begin);
      if (end == std::string::npos) end = names.size();
      const std::string entry = names.substr(begin, end - begin);
      const auto colon = entry.find(':');
      out[entry.substr(0, colon)] = entry.substr(colon + 1);
      begin = end + 1;
    }
    return out;
  }
};

template <class Record>
void expect_field_columns(std::map<std::string, std::string>& columns, const std::string& table) {
  core::for_each_field<Record>([&](const auto& field) {
    using Value = std::remove_cvref_t<decltype(Record{}.*field.member)>;
    const std::string name(field.name);
    ASSERT_TRUE(columns.contains(name)) << table << " has no column " << name;
    EXPECT_EQ(columns[name], detail::sql_type<Value>()) << table << "." << name;
    columns.erase(name);
  });
}

void expect_only(const std::map<std::string, std::string>& rest, std::set<std::string> expected,
                 const std::string& table) {
  std::set<std::string> names;
  for (const auto& [name, type] : rest) names.insert(name);
  EXPECT_EQ(names, expected) << table << ": columns besides the field list's";
}

TEST_F(RecordColumnsTest, TrialsTableHasAColumnPerTrialResultField) {
  auto trials = columns("trials");
  expect_field_columns<core::TrialResult>(trials, "trials");
  expect_only(trials,
              {"experiment_id", "point", "trial", "seed", "worker", "run_seconds", "core_version",
               "build_flags", "stored_at"},
              "trials");
}

TEST_F(RecordColumnsTest, StabilityTableHasAColumnPerSampledAndContinuousField) {
  auto stability = columns("stability");
  expect_field_columns<core::DiscreteStability>(stability, "stability");
  expect_field_columns<core::ContinuousStability>(stability, "stability");
  expect_only(stability,
              {"experiment_id", "point", "worker", "run_seconds", "core_version", "build_flags",
               "stored_at"},
              "stability");
}

// The adaptive experiments' tables and failed_jobs are their rows' field lists and no more
// (failed_jobs besides its experiment_id): the INSERTs and SELECTs name no other column.
TEST_F(RecordColumnsTest, ThresholdsTableIsStoredThresholdFieldList) {
  auto thresholds = columns("thresholds");
  expect_field_columns<StoredThreshold>(thresholds, "thresholds");
  expect_only(thresholds, {}, "thresholds");
}

TEST_F(RecordColumnsTest, BoundariesTableIsStoredBoundaryFieldList) {
  auto boundaries = columns("boundaries");
  expect_field_columns<StoredBoundary>(boundaries, "boundaries");
  expect_only(boundaries, {}, "boundaries");
}

TEST_F(RecordColumnsTest, FailedJobsTableIsFailedJobFieldListAfterItsExperiment) {
  auto failed_jobs = columns("failed_jobs");
  expect_field_columns<FailedJob>(failed_jobs, "failed_jobs");
  expect_only(failed_jobs, {"experiment_id"}, "failed_jobs");
}

TEST_F(RecordColumnsTest, TrialRowsAreTheRowsOfBefore) {
  std::int64_t id = 0;
  {
    ResultStore store(path_);
    id = store.create_experiment(testing_support::speed_sweep(), "0.1.0");
    StoredTrial steady = testing_support::make_trial(id, 0, 0);
    StoredTrial skid = testing_support::make_trial(id, 0, 1);
    skid.result.skid = skid.result.fell = true;
    skid.result.skid_time = 12.5;
    skid.result.intervals = 1250;
    store.insert_trials(std::vector{steady, skid});
  }
  // Every stored value but stored_at, as SQLite quotes it (exact, with its type).
  const std::string row =
      "SELECT quote(experiment_id) || ',' || quote(point) || ',' || quote(trial) || ',' || "
      "quote(seed) || ',' || "
      "quote(skid) || ',' || quote(fell) || ',' || quote(skid_time) || ',' || quote(rms_cog_lean) "
      "|| ',' || "
      "quote(max_curvature) || ',' || quote(max_steer_rate) || ',' || quote(rms_steer) || ',' || "
      "quote(rms_upper_lean) || ',' || quote(intervals) || ',' || quote(worker) || ',' || "
      "quote(run_seconds) "
      "FROM trials WHERE trial = ";
  EXPECT_EQ(query_text(path_, row + "0"),
            "1,0,0,-7046029254386353131,0,0,NULL,0.02,0.1,1.5,3.33333333333333314829e-01,0.3,3000,'"
            "worker-a',0.25");
  EXPECT_EQ(query_text(path_, row + "1"),
            "1,0,1,-7046029254386353132,1,1,12.5,0.020001,0.1,1.5,3.33333333333333314829e-01,0.3,"
            "1250,'worker-a',0.25");
}

// The experiments row is bound and read by two field lists (experiment_table.hpp): what its
// INSERT writes, and what changes as it runs, two of whose fields are counts of failed jobs.
TEST_F(RecordColumnsTest, ExperimentsTableIsTheExperimentColumnsAndStateFieldLists) {
  auto experiments = columns("experiments");
  expect_field_columns<detail::ExperimentColumns>(experiments, "experiments");
  experiments["results_failed"] = detail::sql_type<std::int64_t>();
  experiments["results_retried"] = detail::sql_type<std::int64_t>();
  expect_field_columns<detail::ExperimentState>(experiments, "experiments");
  expect_only(experiments, {}, "experiments");
}

}  // namespace
}  // namespace bikeofc::storage
