// The storing path's multi-row INSERTs (issue 31): a batch stored 64 rows per statement
// gives the very rows, rowids, counts and errors of the one-row path
// (BIKEOFC_INSERT_ROWS=1), duplicates included.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;
using testing_support::query_text;
using testing_support::speed_sweep;
using testing_support::TemporaryDirectory;

// Sets BIKEOFC_INSERT_ROWS for the scope of one store's inserts.
class InsertRows {
 public:
  explicit InsertRows(int rows) {
    ::setenv("BIKEOFC_INSERT_ROWS", std::to_string(rows).c_str(), 1);
  }
  ~InsertRows() { ::unsetenv("BIKEOFC_INSERT_ROWS"); }
};

// Two experiments' trials in an order that mixes full runs of 64 rows, a change of
// experiment inside a run, and a tail of single rows.
std::vector<StoredTrial> mixed_batch(std::int64_t first, std::int64_t second) {
  std::vector<StoredTrial> rows;
  for (int trial = 0; trial < 150; ++trial) rows.push_back(make_trial(first, trial % 3, trial / 3));
  for (int trial = 0; trial < 70; ++trial) rows.push_back(make_trial(second, 1, trial));
  for (int trial = 150; trial < 200; ++trial)
    rows.push_back(make_trial(first, trial % 3, trial / 3));
  rows[7].result.skid = true;  // a NULL-free optional and a flag that differ from the rest
  rows[7].result.skid_time = 12.5;
  return rows;
}

struct StoredTrialRow {
  std::int64_t first_count = 0, second_count = 0, again = 0;
  std::string dump;  // every column of every row, rowid first, in rowid order
};

StoredTrialRow store_with(int rows_per_insert, const std::string& path) {
  InsertRows setting(rows_per_insert);
  ResultStore store(path);
  const std::int64_t first = store.create_experiment(speed_sweep(3, 100, "a"), "0.1.0");
  const std::int64_t second = store.create_experiment(speed_sweep(3, 100, "b"), "0.1.0");
  const std::vector<StoredTrial> batch = mixed_batch(first, second);
  StoredTrialRow out;
  out.first_count = store.insert_trials(batch);
  // The same rows again, and half of them with new ones: only the new are stored.
  out.again = store.insert_trials(batch);
  std::vector<StoredTrial> half(batch.begin(), batch.begin() + 110);
  for (int trial = 100; trial < 180; ++trial) half.push_back(make_trial(second, 2, trial));
  out.second_count = store.insert_trials(half);
  out.dump = query_text(
      path,
      "SELECT group_concat(line, char(10)) FROM (SELECT trial_rows.rowid || '|' || experiment_id "
      "|| '|' || "
      "point || '|' || trial || '|' || seed || '|' || skid || '|' || fell || '|' || "
      "ifnull(skid_time, 'null') || '|' || quote(rms_cog_lean) || '|' || quote(max_curvature) || "
      "'|' || quote(max_steer_rate) || '|' || quote(rms_steer) || '|' || quote(rms_upper_lean) || "
      "'|' || intervals || '|' || worker || '|' || quote(run_seconds) || '|' || core_version || "
      "'|' || build_flags || '|' || provenance_id AS line FROM trial_rows JOIN provenance ON "
      "provenance.id = provenance_id ORDER BY trial_rows.rowid)");
  const std::string done = query_text(path, "SELECT group_concat(results_done) FROM experiments");
  out.dump += "\n" + done;
  return out;
}

TEST(MultiRowInsert, StoresWhatTheOneRowPathStoresRowidsCountsAndAll) {
  TemporaryDirectory dir;
  const StoredTrialRow one = store_with(1, (dir.path() / "one.db").string());
  const StoredTrialRow many = store_with(64, (dir.path() / "many.db").string());
  EXPECT_EQ(one.first_count, 270);
  EXPECT_EQ(one.again, 0);
  EXPECT_EQ(one.second_count, 80);
  EXPECT_EQ(many.first_count, one.first_count);
  EXPECT_EQ(many.again, one.again);
  EXPECT_EQ(many.second_count, one.second_count);
  EXPECT_EQ(many.dump, one.dump);
  EXPECT_EQ(std::count(many.dump.begin(), many.dump.end(), '\n'), 350);  // a line per row
  EXPECT_NE(many.dump.find("\n200,150"), std::string::npos)
      << "results_done: " << many.dump.substr(many.dump.rfind('\n'));
}

// A row of an unknown point inside a full run of 64 is named, and nothing of the batch is
// stored, as on the one-row path.
TEST(MultiRowInsert, ARowOfAnUnknownPointIsNamedAndNothingOfTheBatchStored) {
  TemporaryDirectory dir;
  InsertRows setting(64);
  ResultStore store((dir.path() / "bad.db").string());
  const std::int64_t id = store.create_experiment(speed_sweep(3, 100), "0.1.0");
  std::vector<StoredTrial> batch;
  for (int trial = 0; trial < 128; ++trial) batch.push_back(make_trial(id, 0, trial));
  batch[70].point = 9;  // no such point
  try {
    store.insert_trials(batch);
    FAIL() << "stored a trial of an unknown point";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("point 9, trial 70"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(query_text((dir.path() / "bad.db").string(), "SELECT COUNT(*) FROM trials"), "0");
}

}  // namespace
}  // namespace bikeofc::storage
