// The rows of the thresholds, boundaries and failed_jobs tables, every stored value as SQLite
// quotes it (exact, with its type), are the rows the store wrote before those rows were bound
// from field lists (the expected texts were read from files written by commit f0f97f2):
// the field lists change how the store spells its SQL, never what it stores.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"
#include "stored_thresholds.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::query_text;

// Every column of `table`'s rows (but `leave_out`) as "quote(a),quote(b),...", one line a
// row, in the primary key's order.
std::string quoted_rows(const std::string& path, const std::string& table,
                        const std::string& order_by, const std::string& leave_out = "") {
  const std::string columns = query_text(
      path,
      "SELECT group_concat('quote(' || name || ')', \" || ',' || \") FROM (SELECT name FROM "
      "pragma_table_info('" +
          table + "') WHERE name != '" + leave_out + "' ORDER BY cid)");
  return query_text(path, "SELECT group_concat(row, char(10)) FROM (SELECT " + columns +
                              " AS row FROM " + table + " ORDER BY " + order_by + ")");
}

TEST(StoredRowBytes, ThresholdRowsAreTheRowsOfBefore) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "t.db").string();
  {
    ResultStore store(path);
    const std::int64_t id = store.create_experiment(speed_window_spec(30), "0.1.0");
    std::vector<StoredThreshold> rows(2);
    for (int k = 0; k < 2; ++k) {
      StoredThreshold& row = rows[k];
      row.experiment_id = id;
      row.grid_point = k;
      row.edge = k == 0 ? "lower" : "single";
      row.values = {{"noise", 0.1 + 0.2 * k}, {"mode", "a\"b"}};
      row.status = k == 0 ? "running" : "budget_spent";
      row.estimate = 1.0 / 3.0 + k;
      row.interval_low = -1e-300;
      row.interval_high = 2.0 / 3.0;
      row.credibility = 0.95;
      row.trials = 16 + k;
      row.skids = 5;
      row.rounds = 2;
      row.curve_threshold = 1.0 / 3.0 + 1e-17;
      row.curve_slope = 12.5;
      row.curve_lapse = std::nextafter(0.004, 1.0);
    }
    store.store_thresholds(rows);
  }
  EXPECT_EQ(quoted_rows(path, "thresholds", "grid_point, edge"),
            R"(1,0,'lower','{"mode":"a\"b","noise":0.1}','running',3.33333333333333314829e-01,)"
            R"(-1.0e-300,6.66666666666666629659e-01,0.95,16,5,2,3.33333333333333314829e-01,12.5,)"
            R"(4.00000000000000095062e-03)"
            "\n"
            R"(1,1,'single','{"mode":"a\"b","noise":0.30000000000000004}','budget_spent',)"
            R"(1.33333333333333325931e+00,-1.0e-300,6.66666666666666629659e-01,0.95,17,5,2,)"
            R"(3.33333333333333314829e-01,12.5,4.00000000000000095062e-03)");
}

TEST(StoredRowBytes, BoundaryRowsAreTheRowsOfBefore) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "b.db").string();
  {
    ResultStore store(path);
    const std::int64_t id =
        store.create_experiment(testing_support::boundary_plane_spec(), "0.1.0");
    std::vector<StoredBoundary> rows(2);
    for (int k = 0; k < 2; ++k) {
      rows[k].experiment_id = id;
      rows[k].grid_point = k;
      rows[k].values = {{"tau3", k == 0 ? 0.2 : 0.1 + 0.2}};
      rows[k].status = k == 0 ? "tracing" : "done";
      rows[k].level = 1 + k;
      rows[k].evaluations = 9;
      rows[k].lattice_points = 5;
      rows[k].stable_fraction = 1.0 / 3.0;
    }
    rows[1].polylines = {{{0.1 + 0.2, 1.0 / 3.0}, {7.5, 2.5}, {0.1 + 0.2, 1.0 / 3.0}},
                         {{0.0, 1e-300}, {30.0, 10.0}}};
    store.store_boundaries(rows);
  }
  EXPECT_EQ(quoted_rows(path, "boundaries", "grid_point"),
            R"(1,0,'{"tau3":0.2}','tracing',1,9,5,3.33333333333333314829e-01,'[]')"
            "\n"
            R"(1,1,'{"tau3":0.30000000000000004}','done',2,9,5,3.33333333333333314829e-01,)"
            R"('[[[0.30000000000000004,0.3333333333333333],[7.5,2.5],)"
            R"([0.30000000000000004,0.3333333333333333]],[[0.0,1e-300],[30.0,10.0]]]')");
}

TEST(StoredRowBytes, FailedJobRowsAreTheRowsOfBefore) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "f.db").string();
  {
    ResultStore store(path);
    const std::int64_t id = store.create_experiment(testing_support::speed_sweep(), "0.1.0");
    store.record_failed_job(id, 1, 0, 10, "worker lost: 'w-1'");
    store.record_failed_job(id, 2, 5, 3, "");
    store.record_failed_job(id, 1, 0, 4, "again");  // replaces the first
  }
  EXPECT_EQ(quoted_rows(path, "failed_jobs", "point, first_trial", "failed_at"),
            "1,1,0,4,'again'\n1,2,5,3,''");
}

// The summary blocks of a "store": "summary" experiment, every value of both a block's counts
// and bitmaps (one above 2^63) and each measure's moments, recorded from the store before the
// counts and moments were bound from their field lists (commit 991d841).
TEST(StoredRowBytes, TrialBlockRowsAreTheRowsOfBefore) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "blocks.db").string();
  {
    ResultStore store(path);
    const std::int64_t id = store.create_experiment(
        spec::parse_experiment({{"name", "summary"},
                                {"model", "sdp"},
                                {"trials", 70},
                                {"store", "summary"},
                                {"sweep", {{"speed_fraction", {0.9, 1.1}}}}}),
        "0.1.0");
    std::vector<StoredTrialBlock> rows(2);
    for (int k = 0; k < 2; ++k) {
      StoredTrialBlock& row = rows[k];
      row.experiment_id = id;
      row.point = 1 - k;
      row.worker = "host/1";
      row.core_version = "0.1.0+abc";
      row.build_flags = "GNU";
      core::TrialBlockSummary& block = row.block;
      block.first_trial = 64 * k;
      block.trials = k == 0 ? 64 : 6;
      block.skids = 3 + k;
      block.falls = 1;
      block.skid_bits = k == 0 ? 0x8000000000000005ULL : 0x1fULL;
      block.fell_bits = k == 0 ? 0x8000000000000000ULL : 0x1ULL;
      int n = 0;
      for (core::MeasureMoments* m :
           {&block.skid_time, &block.rms_cog_lean, &block.max_curvature, &block.max_steer_rate,
            &block.rms_steer, &block.rms_upper_lean, &block.balance_metric}) {
        m->count = n + k;
        m->mean = 1.0 / (3.0 + n);
        m->m2 = 1e-300 * (n + 1);
        m->min = -0.1 * n;
        m->max = 0.1 + 0.2 * n;
        ++n;
      }
      block.run_seconds = 0.5 + k;
    }
    EXPECT_EQ(store.insert_trial_blocks(rows), 70);
    EXPECT_EQ(store.trial_blocks(id, 1).at(0).block, rows[0].block);
  }
  EXPECT_EQ(
      quoted_rows(path, "trial_blocks", "point, first_trial", "stored_at"),
      R"(1,0,64,6,4,1,31,1,1,3.33333333333333314829e-01,1.0e-300,0.0,0.1,2,0.25,2.0e-300,-0.1)"
      R"(,3.00000000000000044408e-01,3,0.2,3.0e-300,-0.2,0.5,4,1.66666666666666657414e-01,4.0)"
      R"(e-300,-3.00000000000000044408e-01,7.00000000000000066613e-01,5,1.4285714285714284921)"
      R"(2e-01,5.0e-300,-0.4,0.9,6,0.125,6.0e-300,-0.5,1.1,7,1.11111111111111104943e-01,7.0e-)"
      R"(300,-6.00000000000000088817e-01,1.30000000000000026645e+00,'host/1',1.5,'0.1.0+abc',)"
      R"('GNU')"
      "\n"
      R"(1,1,0,64,3,1,-9223372036854775803,-9223372036854775808,0,3.33333333333333314829e-01,)"
      R"(1.0e-300,0.0,0.1,1,0.25,2.0e-300,-0.1,3.00000000000000044408e-01,2,0.2,3.0e-300,-0.2)"
      R"(,0.5,3,1.66666666666666657414e-01,4.0e-300,-3.00000000000000044408e-01,7.00000000000)"
      R"(000066613e-01,4,1.42857142857142849212e-01,5.0e-300,-0.4,0.9,5,0.125,6.0e-300,-0.5,1)"
      R"(.1,6,1.11111111111111104943e-01,7.0e-300,-6.00000000000000088817e-01,1.3000000000000)"
      R"(0026645e+00,'host/1',0.5,'0.1.0+abc','GNU')");
}

// The experiments row of each kind, as stored by its INSERT and its status's UPDATE (but the
// times, which are the clock's), recorded from the store before the row was bound from its
// field list (commit 016a990); and read back.
TEST(StoredRowBytes, ExperimentRowsAreTheRowsOfBefore) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "e.db").string();
  {
    ResultStore store(path);
    spec::ExperimentSpec trials = testing_support::speed_sweep(2, 3, "it's \"quoted\"");
    trials.seed = 0xfedcba9876543210ULL;  // above 2^63: stored as its two's complement
    const std::int64_t a = store.create_experiment(trials, "0.1.0+abc");
    store.create_experiment(speed_window_spec(30), "0.1.0");
    const std::int64_t c = store.create_experiment(testing_support::boundary_plane_spec(), "0.2.0");
    store.create_experiment(spec::parse_experiment({{"name", "map"},
                                                    {"kind", "stability"},
                                                    {"model", "bdp"},
                                                    {"sweep", {{"speed_fraction", {0.9, 1.1}}}}}),
                            "0.2.0");
    // The times are in milliseconds: a status set in the millisecond of the creation would
    // leave updated_at equal to created_at (it did, once in CI).
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    store.set_status(a, ExperimentStatus::failed, "disk full: 'x'");
    store.set_status(c, ExperimentStatus::running);
    const auto row = store.experiment(a);
    ASSERT_TRUE(row);
    EXPECT_EQ(row->seed, 0xfedcba9876543210ULL);
    EXPECT_EQ(row->status, ExperimentStatus::failed);
    EXPECT_EQ(row->status_message, "disk full: 'x'");
    EXPECT_EQ(row->axes, std::vector<std::string>{"speed_fraction"});
    EXPECT_EQ(spec::trials_per_point(row->computation), 3);
    EXPECT_EQ(row->results_total, 6);
    EXPECT_EQ(row->spec_json, trials.document.dump());
  }
  // updated_at is created_at until the status is set.
  const std::string rows =
      query_text(path,
                 "SELECT group_concat(quote(id) || ',' || quote(name) || ',' || quote(status) || "
                 "',' || quote(status_message) || ',' || quote(spec_json) || ',' || "
                 "quote(spec_hash) || ',' || quote(core_version) || ',' || quote(axes_json) || "
                 "',' || quote(seed) || ',' || quote(kind) || ',' || quote(trials_per_point) || "
                 "',' || quote(results_total) || ',' || quote(results_done) || ',' || "
                 "(created_at = updated_at) || ',' || length(created_at), char(10)) FROM "
                 "(SELECT * FROM experiments ORDER BY id)");
  // Every column is named above.
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM pragma_table_info('experiments')"), "15");
  EXPECT_EQ(
      rows,
      R"(1,'it''s "quoted"','failed','disk full: ''x''','{"model":"sdp","name":"it''s \"quote)"
      R"(d\"","sweep":{"speed_fraction":{"linspace":[0.9,1.1,2]}},"trials":3}','061ba2ddaffe5)"
      R"(dd5','0.1.0+abc','["speed_fraction"]',-81985529216486896,'trials',3,6,0,0,24)"
      "\n"
      R"(2,'speed-window','queued','','{"kind":"threshold","model":"sdp","name":"speed-window)"
      R"(","sweep":{"noise":[0.01,0.02]},"threshold":{"levels":11,"range":[0.9,1.1],"stimulus)"
      R"(":"speed_fraction","target":0.5,"trial_budget":30,"window":{"inside":1.0}}}','7a45b5)"
      R"(e53b9e526a','0.1.0','["noise","speed_fraction"]',1,'threshold',NULL,120,0,1,24)"
      "\n"
      R"(3,'plane','running','','{"boundary":{"coarse_points":3,"levels":1,"x":{"parameter":")"
      R"(kb1","range":[0,30]},"y":{"parameter":"kb2","range":[0,10]}},"kind":"boundary","mode)"
      R"(l":"sdp","name":"plane","parameters":{"controller":"pd_delay","subject":"A"},"sweep")"
      R"(:{"tau3":[0.2,0.3]}}','b18097c4bcee7963','0.2.0','["tau3","kb1","kb2"]',1,'boundary')"
      R"(,NULL,50,0,0,24)"
      "\n"
      R"(4,'map','queued','','{"kind":"stability","model":"bdp","name":"map","sweep":{"speed_)"
      R"(fraction":[0.9,1.1]}}','2fd1edd0c5ab2d17','0.2.0','["speed_fraction"]',1,'stability')"
      R"(,NULL,2,0,1,24)");
}

}  // namespace
}  // namespace bikeofc::storage
