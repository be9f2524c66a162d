// The schema's CHECK lists are written in from C++'s names (storage/src/check_lists.hpp), and
// a file whose list lacks a name of this build's (made by a build with fewer kinds) is widened
// when opened read-write, in the open's migration, with every row kept; a list with a name
// this build lacks (a newer build's) is never narrowed, and its rows are refused by name, never
// misread (docs/DATABASE.md, "Kinds and models added").

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/spec/computation.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"
#include "stored_thresholds.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::query_text;

void run_sql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* message = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
  const std::string error = message ? message : "";
  sqlite3_free(message);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << error;
}

// Edits the experiments table's stored DDL as a build with other kinds would have made it
// (CHECK lists change no stored byte of a row, so SQLite allows this edit).
void rewrite_experiments_ddl(const std::string& path, const std::string& from,
                             const std::string& to) {
  run_sql(path, "PRAGMA writable_schema = ON; UPDATE sqlite_schema SET sql = replace(sql, '" +
                    from + "', '" + to +
                    "') WHERE type = 'table' AND name = 'experiments';"
                    "PRAGMA writable_schema = OFF;");
}

// "kind IN (...)" as the experiments table's DDL has it.
std::string stored_kind_list(const std::string& path) {
  const std::string text =
      query_text(path,
                 "SELECT substr(sql, instr(sql, 'kind IN (')) FROM sqlite_schema WHERE "
                 "type = 'table' AND name = 'experiments'");
  return text.substr(0, text.find(')') + 1);
}

// "kind IN (...)" of `kinds`, as the schema script writes the list.
std::string kind_list(const std::vector<std::string_view>& kinds) {
  std::string list;
  for (const std::string_view kind : kinds)
    list += (list.empty() ? "'" : ", '") + std::string(kind) + "'";
  return "kind IN (" + list + ")";
}

// The newest kind of this build's (the list's last), which a build with fewer kinds lacks.
std::string newest_kind() { return std::string(spec::kind_names().back()); }

// Every row of the tables the widening rebuilds, or that refer to them, as SQLite quotes it.
std::string rows_kept(const std::string& path) {
  std::string rows;
  for (const char* sql :
       {"SELECT group_concat(quote(id) || quote(name) || quote(status) || quote(status_message) || "
        "quote(spec_json) || quote(spec_hash) || quote(core_version) || quote(axes_json) || "
        "quote(seed) || quote(kind) || quote(trials_per_point) || quote(results_total) || "
        "quote(results_done) || quote(created_at) || quote(updated_at), '|') FROM experiments",
        "SELECT group_concat(experiment_id || ':' || point || ':' || values_json || ':' || model "
        "|| ':' || quote(speed_fraction), '|') FROM points",
        "SELECT group_concat(experiment_id || ':' || point || ':' || trial || ':' || skid, '|') "
        "FROM trials",
        "SELECT group_concat(experiment_id || ':' || grid_point || ':' || edge, '|') FROM "
        "thresholds"}) {
    rows += query_text(path, sql) + "\n";
  }
  return rows;
}

const char* insert_experiment(int id, const std::string& kind) {
  static std::string sql;
  sql =
      "INSERT INTO experiments (id, name, spec_json, spec_hash, core_version, seed, kind, "
      "trials_per_point, results_total, created_at, updated_at) VALUES (" +
      std::to_string(id) + ", 'k', '{}', 'h', '0.1.0', 1, '" + kind + "', " +
      (kind == "trials" ? "1" : "NULL") + ", 1, 't', 't')";
  return sql.c_str();
}

// A file of this version with a trials experiment (3 points, 2 trials stored) and a threshold
// experiment with a threshold row: what the widening must keep.
void make_two_experiments(const std::string& path) {
  ResultStore store(path);
  const std::int64_t trials = store.create_experiment(testing_support::speed_sweep(), "0.1.0");
  std::vector<StoredTrial> rows{testing_support::make_trial(trials, 0, 0),
                                testing_support::make_trial(trials, 1, 0)};
  store.insert_trials(rows);
  const std::int64_t threshold = store.create_experiment(speed_window_spec(30), "0.1.0");
  StoredThreshold row;
  row.experiment_id = threshold;
  row.edge = "single";
  row.values = nlohmann::json::object();
  row.status = "running";
  store.store_thresholds(std::span(&row, 1));
}

TEST(CheckLists, ANewFileHasThisBuildsNamesInEachList) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "new.db").string();
  { ResultStore store(path); }
  EXPECT_EQ(stored_kind_list(path), kind_list(spec::kind_names()));
  int id = 1;
  for (const std::string_view kind : spec::kind_names()) {
    EXPECT_EQ(query_text(
                  path, std::string(insert_experiment(id++, std::string(kind))) + " RETURNING kind",
                  true),
              kind);
  }
  EXPECT_NE(query_text(path, insert_experiment(id, "fifth"), true).find("CHECK constraint"),
            std::string::npos);
  for (const std::string_view model : core::find_parameter("model")->choices) {
    EXPECT_EQ(query_text(path,
                         "INSERT INTO points (experiment_id, point, values_json, model) VALUES "
                         "(1, " +
                             std::to_string(id++) + ", '{}', '" + std::string(model) +
                             "') RETURNING model",
                         true),
              model);
  }
}

TEST(CheckLists, AFileWhoseKindListLacksAKindIsWidenedOnOpenWithEveryRowKept) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "narrow.db").string();
  make_two_experiments(path);
  std::vector<std::string_view> older_kinds = spec::kind_names();
  older_kinds.pop_back();
  rewrite_experiments_ddl(path, ", ''" + newest_kind() + "''", "");
  ASSERT_EQ(stored_kind_list(path), kind_list(older_kinds));
  ASSERT_NE(query_text(path, insert_experiment(9, newest_kind()), true).find("CHECK constraint"),
            std::string::npos);
  const std::string before = rows_kept(path);
  {
    ResultStore store(path);
    EXPECT_EQ(store.experiments().size(), 2u);
    EXPECT_EQ(store.thresholds(2).size(), 1u);
  }
  EXPECT_EQ(stored_kind_list(path), kind_list(spec::kind_names()));
  EXPECT_EQ(rows_kept(path), before);
  EXPECT_EQ(query_text(path, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path, "PRAGMA foreign_key_check"), "(no row)");
  EXPECT_EQ(query_text(path,
                       "SELECT COUNT(*) FROM sqlite_schema WHERE sql LIKE '%\\_old%' "
                       "ESCAPE '\\'"),
            "0");
  EXPECT_EQ(query_text(path,
                       "SELECT COUNT(*) FROM sqlite_schema WHERE name = "
                       "'experiments_by_hash'"),
            "1");
  // The kind is accepted now, and deleting an experiment still cascades to its rows.
  EXPECT_EQ(
      query_text(path, std::string(insert_experiment(9, newest_kind())) + " RETURNING id", true),
      "9");
  run_sql(path, "PRAGMA foreign_keys = ON; DELETE FROM experiments WHERE id IN (1, 2);");
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM points"), "0");
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM trials"), "0");
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM thresholds"), "0");
}

TEST(CheckLists, ANewerBuildsKindIsNeverDroppedAndItsExperimentIsRefusedNotMisread) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "newer.db").string();
  make_two_experiments(path);
  // A build of the same schema version with a kind "fifth" and without the newest kind.
  rewrite_experiments_ddl(path, "''" + newest_kind() + "''", "''fifth''");
  run_sql(path, insert_experiment(3, "fifth"));
  const std::string before = rows_kept(path);
  {
    ResultStore store(path);  // widens the list to this build's kinds and the file's
    EXPECT_EQ(store.experiment(1)->name, "speed");
    try {
      store.experiment(3);
      ADD_FAILURE() << "an experiment of an unknown kind was read";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find("kind 'fifth'"), std::string::npos) << error.what();
    }
  }
  std::vector<std::string_view> widened = spec::kind_names();
  widened.push_back("fifth");
  EXPECT_EQ(stored_kind_list(path), kind_list(widened));
  EXPECT_EQ(rows_kept(path), before);
  EXPECT_EQ(query_text(path, "PRAGMA integrity_check"), "ok");
  // Opened again, nothing is rebuilt: the list has every name of this build's.
  const std::string ddl =
      query_text(path, "SELECT sql FROM sqlite_schema WHERE name = 'experiments'");
  { ResultStore store(path); }
  EXPECT_EQ(query_text(path, "SELECT sql FROM sqlite_schema WHERE name = 'experiments'"), ddl);
}

// A points table whose model list lacks one, with a column this build's layout lacks (a
// parameter that a newer build of the same version added): the rebuild keeps the column and
// its values, as it keeps every row.
TEST(CheckLists, ARebuiltTableKeepsAColumnThisBuildLacks) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "points.db").string();
  make_two_experiments(path);
  run_sql(path,
          "ALTER TABLE points ADD COLUMN future_gain REAL; UPDATE points SET future_gain = point "
          "+ 0.5 WHERE experiment_id = 1;"
          "PRAGMA writable_schema = ON; UPDATE sqlite_schema SET sql = replace(sql, ', "
          "''bikebot''', '') WHERE type = 'table' AND name = 'points'; PRAGMA writable_schema = "
          "OFF;");
  const std::string has_bikebot =
      "SELECT instr(sql, '''bikebot''') > 0 FROM sqlite_schema WHERE name = 'points'";
  const std::string gains =
      "SELECT group_concat(quote(future_gain)) FROM (SELECT * FROM points ORDER BY "
      "experiment_id, point)";
  ASSERT_EQ(query_text(path, has_bikebot), "0");
  const std::string before = rows_kept(path) + query_text(path, gains);
  { ResultStore store(path); }
  EXPECT_EQ(query_text(path, has_bikebot), "1");
  EXPECT_EQ(rows_kept(path) + query_text(path, gains), before);
  EXPECT_EQ(query_text(path,
                       "SELECT group_concat(future_gain) FROM (SELECT * FROM points WHERE "
                       "experiment_id = 1 ORDER BY point)"),
            "0.5,1.5,2.5");
  EXPECT_EQ(query_text(path, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path, "PRAGMA foreign_key_check"), "(no row)");
  // The trigger that deletes a point's trials is there again.
  EXPECT_EQ(query_text(path,
                       "SELECT COUNT(*) FROM sqlite_schema WHERE type = 'trigger' AND name = "
                       "'points_delete_trials' AND tbl_name = 'points'"),
            "1");
}

// The lists as earlier builds wrote them, by hand and broken over lines, are read as lists: a
// file with every name of this build's is opened without a rebuild.
TEST(CheckLists, AListBrokenOverLinesWithEveryNameIsNotRebuilt) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "wrapped.db").string();
  make_two_experiments(path);
  rewrite_experiments_ddl(path, "''stability'', ''threshold''",
                          "''stability'',\n                                 ''threshold''");
  const std::string ddl =
      query_text(path, "SELECT sql FROM sqlite_schema WHERE name = 'experiments'");
  ASSERT_NE(ddl.find("'stability',\n"), std::string::npos);
  { ResultStore store(path); }
  EXPECT_EQ(query_text(path, "SELECT sql FROM sqlite_schema WHERE name = 'experiments'"), ddl);
}

}  // namespace
}  // namespace bikeofc::storage
