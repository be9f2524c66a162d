#pragma once
// Helpers of the storage tests: a temporary directory per test, a small sweep and a trial.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <random>
#include <string>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::storage::testing_support {

// A fresh directory, removed afterwards even when the test fails.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device random;
    path_ = std::filesystem::temp_directory_path() /
            ("bikeofc-storage-" + std::string(info->name()) + "-" + std::to_string(random()));
    std::filesystem::create_directories(path_);
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline spec::ExperimentSpec speed_sweep(int points = 3, int trials = 10,
                                        const std::string& name = "speed") {
  return spec::parse_experiment(
      nlohmann::json{{"name", name},
                     {"model", "sdp"},
                     {"trials", trials},
                     {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, points}}}}}}});
}

inline StoredTrial make_trial(std::int64_t experiment, std::int64_t point, std::int64_t index) {
  StoredTrial t;
  t.experiment_id = experiment;
  t.point = point;
  t.trial = index;
  t.seed = 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(index);
  t.result.skid = false;
  t.result.fell = false;
  t.result.rms_cog_lean = 0.02 + 1e-6 * static_cast<double>(index);
  t.result.max_curvature = 0.1;
  t.result.max_steer_rate = 1.5;
  t.result.rms_steer = 1.0 / 3.0;
  t.result.rms_upper_lean = 0.3;
  t.result.intervals = 3000;
  t.worker = "worker-a";
  t.run_seconds = 0.25;
  t.core_version = "0.1.0";
  t.build_flags = "GNU-12 Release";
  return t;
}

// One value of a query on its own connection, as a user of the sqlite3 shell would read it;
// "(error: ...)" when it fails.
inline std::string query_text(const std::string& path, const std::string& sql,
                              bool writable = false) {
  sqlite3* db = nullptr;
  std::string out = "(cannot open)";
  if (sqlite3_open_v2(path.c_str(), &db, writable ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY,
                      nullptr) == SQLITE_OK) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
      out = std::string("(error: ") + sqlite3_errmsg(db) + ")";
    } else {
      const int rc = sqlite3_step(statement);
      if (rc == SQLITE_ROW) {
        const auto* text = sqlite3_column_text(statement, 0);
        out = text != nullptr ? reinterpret_cast<const char*>(text) : "NULL";
      } else {
        out = rc == SQLITE_DONE ? "(no row)" : std::string("(error: ") + sqlite3_errmsg(db) + ")";
      }
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return out;
}

/// A boundary experiment on the kb1-kb2 plane of the PD rider (3 coarse points, 1 level) at two
/// delays.
inline spec::ExperimentSpec boundary_plane_spec() {
  return spec::parse_experiment({{"name", "plane"},
                                 {"kind", "boundary"},
                                 {"model", "sdp"},
                                 {"parameters", {{"controller", "pd_delay"}, {"subject", "A"}}},
                                 {"sweep", {{"tau3", {0.2, 0.3}}}},
                                 {"boundary",
                                  {{"x", {{"parameter", "kb1"}, {"range", {0, 30}}}},
                                   {"y", {{"parameter", "kb2"}, {"range", {0, 10}}}},
                                   {"coarse_points", 3},
                                   {"levels", 1}}}});
}

}  // namespace bikeofc::storage::testing_support
