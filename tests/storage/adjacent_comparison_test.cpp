// The adjacent_comparison view (schemas/results.sql), read with the sqlite3 C API as a user
// would, on a real file whose trials the test wrote: which points it pairs along each axis,
// and its statistics against the analysis library's (cli/report/point_comparison.hpp computes
// `bikeofc compare` with them), paired under common random numbers and unpaired otherwise.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "bikeofc/analysis/comparison.hpp"
#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;
using testing_support::TemporaryDirectory;

constexpr int kTrials = 40;
using Pair = std::pair<std::int64_t, std::int64_t>;

spec::ExperimentSpec grid(const std::string& random_numbers, const std::string& combine) {
  return spec::parse_experiment(
      nlohmann::json{{"name", "grid"},
                     {"model", "sdp"},
                     {"trials", kTrials},
                     {"random_numbers", random_numbers},
                     {"combine", combine},
                     {"sweep", {{{"speed_fraction", {0.9, 1.0}}}, {{"noise", {0.01, 0.02}}}}}});
}

// Trial k of point p: a skid with a probability that grows with p, and measures with a part
// common to trial k of every point (as common random numbers give) plus a per-point part.
StoredTrial trial_of(std::int64_t experiment, std::int64_t point, std::int64_t k) {
  StoredTrial t = make_trial(experiment, point, k);
  const double u = std::fmod(0.6180339887 * static_cast<double>(k * 7 + 3), 1.0);
  const double v = std::fmod(0.7548776662 * static_cast<double>(k * 13 + point * 5 + 1), 1.0);
  t.result.skid = u < 0.08 + 0.05 * static_cast<double>(point) || v < 0.05;
  t.result.rms_cog_lean = 0.02 + 0.01 * u + 0.002 * v + 0.001 * static_cast<double>(point);
  t.result.max_curvature = 0.1 + 0.05 * u + 0.01 * v * static_cast<double>(point + 1);
  return t;
}

struct Row {
  std::string axis;
  std::int64_t point_a, point_b;
  int paired;
  std::int64_t trials_a, skids_a, trials_b, skids_b;
  std::optional<double> low, high, mcnemar, lean, lean_low, lean_high, lean_df;
};

std::optional<double> column(sqlite3_stmt* statement, int i) {
  if (sqlite3_column_type(statement, i) == SQLITE_NULL) return std::nullopt;
  return sqlite3_column_double(statement, i);
}

std::vector<Row> view_rows(const std::string& path, std::int64_t experiment) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  const char* sql =
      "SELECT axis, point_a, point_b, paired, trials_a, skids_a, trials_b, skids_b, "
      "skid_difference_low, skid_difference_high, mcnemar_exact_p, rms_cog_lean_difference, "
      "rms_cog_lean_difference_low, rms_cog_lean_difference_high, rms_cog_lean_df "
      "FROM adjacent_comparison WHERE experiment_id = ? ORDER BY axis, point_a";
  EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &statement, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_bind_int64(statement, 1, experiment);
  std::vector<Row> rows;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    rows.push_back({reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)),
                    sqlite3_column_int64(statement, 1), sqlite3_column_int64(statement, 2),
                    sqlite3_column_int(statement, 3), sqlite3_column_int64(statement, 4),
                    sqlite3_column_int64(statement, 5), sqlite3_column_int64(statement, 6),
                    sqlite3_column_int64(statement, 7), column(statement, 8), column(statement, 9),
                    column(statement, 10), column(statement, 11), column(statement, 12),
                    column(statement, 13), column(statement, 14)});
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return rows;
}

class AdjacentComparison : public ::testing::Test {
 protected:
  std::int64_t store_experiment(const spec::ExperimentSpec& spec, int trials = kTrials) {
    ResultStore store(path_);
    const std::int64_t id = store.create_experiment(spec, "0.1.0");
    std::vector<StoredTrial> rows;
    for (std::int64_t p = 0; p < spec.point_count(); ++p)
      for (std::int64_t k = 0; k < trials; ++k) rows.push_back(trial_of(id, p, k));
    store.insert_trials(rows);
    return id;
  }
  TemporaryDirectory directory_;
  std::string path_ = (directory_.path() / "results.db").string();
};

// Along an axis of a grid, each point pairs with the next value of that axis at the same
// values of the other: speed_fraction (0.9, 1.0) x noise (0.01, 0.02) gives points
// 0 (0.9, 0.01), 1 (0.9, 0.02), 2 (1.0, 0.01), 3 (1.0, 0.02).
TEST_F(AdjacentComparison, PairsTheNextValueOfEachAxisAtTheSameOtherValues) {
  const std::vector<Row> rows = view_rows(path_, store_experiment(grid("common", "grid")));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].axis, "noise");
  EXPECT_EQ(Pair(rows[0].point_a, rows[0].point_b), Pair(0, 1));
  EXPECT_EQ(Pair(rows[1].point_a, rows[1].point_b), Pair(2, 3));
  EXPECT_EQ(rows[2].axis, "speed_fraction");
  EXPECT_EQ(Pair(rows[2].point_a, rows[2].point_b), Pair(0, 2));
  EXPECT_EQ(Pair(rows[3].point_a, rows[3].point_b), Pair(1, 3));
  for (const Row& row : rows) EXPECT_EQ(row.paired, 1);
}

// A zip moves its axes together: each next point is adjacent, listed once per axis.
TEST_F(AdjacentComparison, ZipPairsConsecutivePointsOncePerAxis) {
  const std::vector<Row> rows = view_rows(path_, store_experiment(grid("common", "zip")));
  ASSERT_EQ(rows.size(), 2u);  // zip of two lists of 2: points 0 and 1
  EXPECT_EQ(rows[0].axis, "noise");
  EXPECT_EQ(rows[1].axis, "speed_fraction");
  for (const Row& row : rows) EXPECT_EQ(Pair(row.point_a, row.point_b), Pair(0, 1));
}

struct Expected {
  analysis::PairedCounts counts;
  std::int64_t skids_a = 0, skids_b = 0;
  std::vector<double> lean_a, lean_b;  // paired: over pairs where neither skids
};

Expected expected_of(std::int64_t a, std::int64_t b, bool paired) {
  Expected e;
  for (std::int64_t k = 0; k < kTrials; ++k) {
    const StoredTrial ta = trial_of(1, a, k), tb = trial_of(1, b, k);
    e.skids_a += ta.result.skid;
    e.skids_b += tb.result.skid;
    (ta.result.skid ? (tb.result.skid ? e.counts.both : e.counts.first_only)
                    : (tb.result.skid ? e.counts.second_only : e.counts.neither))++;
    if (paired) {
      if (ta.result.skid || tb.result.skid) continue;
      e.lean_a.push_back(ta.result.rms_cog_lean);
      e.lean_b.push_back(tb.result.rms_cog_lean);
    } else {
      if (!ta.result.skid) e.lean_a.push_back(ta.result.rms_cog_lean);
      if (!tb.result.skid) e.lean_b.push_back(tb.result.rms_cog_lean);
    }
  }
  return e;
}

void expect_near_relative(std::optional<double> actual, double expected, double tolerance,
                          const char* what) {
  ASSERT_TRUE(actual.has_value()) << what;
  EXPECT_NEAR(*actual, expected, tolerance * std::max(1.0, std::abs(expected))) << what;
}

TEST_F(AdjacentComparison, PairedStatisticsAreThoseOfTheAnalysisLibrary) {
  const std::vector<Row> rows = view_rows(path_, store_experiment(grid("common", "grid")));
  ASSERT_EQ(rows.size(), 4u);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.axis + " " + std::to_string(row.point_a) + "-" + std::to_string(row.point_b));
    const Expected e = expected_of(row.point_a, row.point_b, true);
    EXPECT_EQ(row.trials_a, kTrials);
    EXPECT_EQ(row.skids_a, e.skids_a);
    EXPECT_EQ(row.skids_b, e.skids_b);
    const analysis::Interval skid =
        analysis::newcombe_paired_difference(e.counts, 1.959963984540054);
    expect_near_relative(row.low, skid.low, 1e-12, "skid low");
    expect_near_relative(row.high, skid.high, 1e-12, "skid high");
    expect_near_relative(row.mcnemar,
                         analysis::mcnemar_exact_p(e.counts.first_only, e.counts.second_only),
                         1e-12, "McNemar");
    ASSERT_GE(e.lean_a.size(), 21u);  // df >= 20: the view gives the interval
    const analysis::MeanDifference lean =
        analysis::paired_mean_difference(e.lean_a, e.lean_b, 0.95);
    expect_near_relative(row.lean, lean.difference, 1e-12, "lean difference");
    expect_near_relative(row.lean_df, lean.degrees_of_freedom, 0, "lean df");
    // The Cornish-Fisher t quantile: within 1.2e-7 of the exact one at df >= 20.
    const double half = lean.interval.high - lean.difference;
    EXPECT_NEAR(*row.lean_low, lean.interval.low, 2e-7 * half);
    EXPECT_NEAR(*row.lean_high, lean.interval.high, 2e-7 * half);
  }
}

TEST_F(AdjacentComparison, IndependentStreamsGetTheUnpairedStatistics) {
  const std::vector<Row> rows = view_rows(path_, store_experiment(grid("independent", "grid")));
  ASSERT_EQ(rows.size(), 4u);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.axis + " " + std::to_string(row.point_a) + "-" + std::to_string(row.point_b));
    EXPECT_EQ(row.paired, 0);
    EXPECT_FALSE(row.mcnemar.has_value());
    const Expected e = expected_of(row.point_a, row.point_b, false);
    const analysis::Interval skid = analysis::newcombe_unpaired_difference(
        e.skids_a, kTrials, e.skids_b, kTrials, 1.959963984540054);
    expect_near_relative(row.low, skid.low, 1e-12, "skid low");
    expect_near_relative(row.high, skid.high, 1e-12, "skid high");
    const analysis::MeanDifference lean = analysis::welch_mean_difference(e.lean_a, e.lean_b, 0.95);
    expect_near_relative(row.lean_df, lean.degrees_of_freedom, 1e-12, "Welch df");
    const double half = lean.interval.high - lean.difference;
    EXPECT_NEAR(*row.lean_low, lean.interval.low, 2e-7 * half);
    EXPECT_NEAR(*row.lean_high, lean.interval.high, 2e-7 * half);
  }
}

// Below 20 degrees of freedom the expansion is not accurate enough: no interval, but the
// difference and its degrees of freedom.
TEST_F(AdjacentComparison, FewPairsGiveTheDifferenceWithoutAnInterval) {
  const std::vector<Row> rows = view_rows(path_, store_experiment(grid("common", "grid"), 12));
  ASSERT_EQ(rows.size(), 4u);
  for (const Row& row : rows) {
    EXPECT_EQ(row.trials_a, 12);
    EXPECT_TRUE(row.lean.has_value());
    ASSERT_TRUE(row.lean_df.has_value());
    EXPECT_LT(*row.lean_df, 20);
    EXPECT_FALSE(row.lean_low.has_value());
    EXPECT_FALSE(row.lean_high.has_value());
    EXPECT_TRUE(row.low.has_value());  // the skid interval needs no t quantile
  }
}

}  // namespace
}  // namespace bikeofc::storage
