// Every shipped example spec through `bikeofc run`, compared bit for bit with the rows the
// build before the issue-11 refactor stored (tests/golden/shipped-specs.tsv): trial rows
// and stability rows of the SDP and the BDP, OFC and the PD rider (on the SDP and, since
// the batched trial took the bikebot too, bikebot/riders.json's trials), and the swept values
// of every point. Trial experiments run at 2 trials per point; the 10,000-point map is left out
// (its points run the same code as pd-rider-maps.json's 6,724).
//
// A refactor that changes no behaviour leaves this file unchanged. To re-record after an
// intended change of results (and a core version bump), run the test with
// BIKEOFC_RECORD_GOLDEN=<path> and commit the file it writes, saying why in the commit.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

const char* const shipped_specs[] = {
    "quick.json",
    "noise-sweep.json",
    "speed-window.json",
    "maris2023/all.json",
    "maris2023/study1-noise.json",
    "maris2023/study2-learned-noise.json",
    "maris2023/study3-speed.json",
    "maris2023/study3-speed-critical-damping.json",
    "delays/all.json",
    "delays/sdp.json",
    "delays/bdp.json",
    "delays/diagnosis.json",
    "delays/pd-rider-trials.json",
    "delays/pd-rider-maps.json",
    "bikebot/riders.json",
};

// The experiments of every shipped spec in one document, each once (specs share some).
nlohmann::json combined_spec() {
  nlohmann::json experiments = nlohmann::json::array();
  std::set<std::string> names;
  for (const char* file : shipped_specs) {
    std::ifstream in(std::string(BIKEOFC_TEST_SCHEMAS) + "/examples/" + file);
    const nlohmann::json spec = nlohmann::json::parse(in);
    const nlohmann::json listed =
        spec.contains("experiments") ? spec["experiments"] : nlohmann::json::array({spec});
    for (nlohmann::json experiment : listed) {
      if (!names.insert(experiment.at("name").get<std::string>()).second) continue;
      if (experiment.value("kind", "trials") == "trials") experiment["trials"] = 2;
      experiments.push_back(std::move(experiment));
    }
  }
  return {{"experiments", experiments}};
}

// One line per row, columns tab-separated; doubles as %a (exact), NULL as NULL.
std::vector<std::string> dump(const std::string& database, const std::string& table,
                              const std::string& query) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    throw std::runtime_error("cannot open " + database);
  }
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db, query.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
    const std::string error = sqlite3_errmsg(db);
    sqlite3_close(db);
    throw std::runtime_error(error + " in " + query);
  }
  std::vector<std::string> lines;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    std::string line = table;
    for (int column = 0; column < sqlite3_column_count(statement); ++column) {
      char buffer[64];
      switch (sqlite3_column_type(statement, column)) {
        case SQLITE_NULL:
          line += "\tNULL";
          break;
        case SQLITE_INTEGER:
          std::snprintf(buffer, sizeof buffer, "\t%lld",
                        static_cast<long long>(sqlite3_column_int64(statement, column)));
          line += buffer;
          break;
        case SQLITE_FLOAT:
          std::snprintf(buffer, sizeof buffer, "\t%a", sqlite3_column_double(statement, column));
          line += buffer;
          break;
        default:
          line += '\t';
          line += reinterpret_cast<const char*>(sqlite3_column_text(statement, column));
      }
    }
    lines.push_back(std::move(line));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return lines;
}

std::vector<std::string> stored_rows(const std::string& database) {
  std::vector<std::string> rows;
  const auto append = [&](const std::string& table, const std::string& query) {
    for (auto& line : dump(database, table, query)) rows.push_back(std::move(line));
  };
  append("point",
         "SELECT e.name, p.point, p.values_json FROM points p JOIN experiments e ON e.id = "
         "p.experiment_id "
         "ORDER BY e.name, p.point");
  append("trial",
         "SELECT e.name, t.point, t.trial, t.seed, t.skid, t.fell, t.skid_time, t.rms_cog_lean, "
         "t.max_curvature, "
         "t.max_steer_rate, t.rms_steer, t.rms_upper_lean, t.intervals "
         "FROM trials t JOIN experiments e ON e.id = t.experiment_id ORDER BY e.name, t.point, "
         "t.trial");
  append("stability",
         "SELECT e.name, s.point, s.spectral_radius, s.stable, s.dimension, s.control_interval, "
         "s.spectral_abscissa, "
         "s.rightmost_frequency, s.continuous_stable, s.residual "
         "FROM stability s JOIN experiments e ON e.id = s.experiment_id ORDER BY e.name, s.point");
  return rows;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ShippedSpecsGolden, EveryStoredRowIsBitIdenticalToTheRecordedOne) {
  RunnerHarness harness;
  const std::string spec_file = harness.write_file("shipped.json", combined_spec().dump(2));
  const std::string database = harness.file("shipped.db").string();
  const CommandResult run =
      harness.run_cli({"run", spec_file, "--db", database, "--workers", "2", "--quiet", "--domain",
                       std::to_string(harness.domain())},
                      {}, std::chrono::seconds(600));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<std::string> rows = stored_rows(database);

  if (const char* record = std::getenv("BIKEOFC_RECORD_GOLDEN")) {
    std::ofstream out(record);
    for (const auto& row : rows) out << row << '\n';
    GTEST_SKIP() << "recorded " << rows.size() << " rows in " << record;
  }
  const std::vector<std::string> golden =
      read_lines(std::string(BIKEOFC_TEST_GOLDEN_DIR) + "/shipped-specs.tsv");
  ASSERT_GT(golden.size(), 10000u) << "the golden file is missing or truncated";
  EXPECT_EQ(rows.size(), golden.size());
  int differences = 0;
  for (std::size_t i = 0; i < std::min(rows.size(), golden.size()); ++i) {
    if (rows[i] == golden[i]) continue;
    if (++differences <= 10)
      ADD_FAILURE() << "row " << i << "\n  stored:   " << rows[i] << "\n  recorded: " << golden[i];
  }
  EXPECT_EQ(differences, 0) << "rows differing from tests/golden/shipped-specs.tsv";
}

}  // namespace
}  // namespace bikeofc::testing
