// The points table's parameter columns come from core's parameter registry: a new database
// has schema version 5's columns with their types, and a database without a newer
// parameter's column gains it when it is opened.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <string>
#include <utility>
#include <vector>

#include "bikeofc/core/controller_spec.hpp"
#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using Columns = std::vector<std::pair<std::string, std::string>>;  // (name, declared type)

Columns point_columns(const std::string& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  EXPECT_EQ(
      sqlite3_prepare_v2(db, "SELECT name, type FROM pragma_table_info('points') ORDER BY cid", -1,
                         &statement, nullptr),
      SQLITE_OK);
  Columns columns;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    columns.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)),
                         reinterpret_cast<const char*>(sqlite3_column_text(statement, 1)));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return columns;
}

void execute(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(db);
}

// The columns of schema version 5 as schemas/results.sql spelled them before the registry
// generated them: databases made then and now have the same ones, in the same order.
const Columns kVersion5Columns = {{"experiment_id", "INTEGER"},
                                  {"point", "INTEGER"},
                                  {"values_json", "TEXT"},
                                  {"model", "TEXT"},
                                  {"speed", "REAL"},
                                  {"gravity", "REAL"},
                                  {"damping", "TEXT"},
                                  {"damping_ratio", "REAL"},
                                  {"time_constant", "REAL"},
                                  {"hip_torque", "TEXT"},
                                  {"slip_angle", "TEXT"},
                                  {"noise", "REAL"},
                                  {"noise_steer", "REAL"},
                                  {"noise_hip", "REAL"},
                                  {"noise_sensor", "REAL"},
                                  {"motor_fraction", "REAL"},
                                  {"sensor_fraction", "REAL"},
                                  {"speed_fraction", "REAL"},
                                  {"kalman", "TEXT"},
                                  {"noise_model", "TEXT"},
                                  {"motor_delay", "REAL"},
                                  {"sensory_delay", "REAL"},
                                  {"delay_compensation", "TEXT"},
                                  {"controller", "TEXT"},
                                  {"subject", "TEXT"},
                                  {"kh0", "REAL"},
                                  {"kh1", "REAL"},
                                  {"kh2", "REAL"},
                                  {"kh3", "REAL"},
                                  {"kh4", "REAL"},
                                  {"kb1", "REAL"},
                                  {"kb2", "REAL"},
                                  {"kb3", "REAL"},
                                  {"kb4", "REAL"},
                                  {"tau1", "REAL"},
                                  {"tau2", "REAL"},
                                  {"tau3", "REAL"},
                                  {"tau4", "REAL"},
                                  {"cost_steer", "REAL"},
                                  {"cost_upper_body", "REAL"},
                                  {"effort_steer", "REAL"},
                                  {"effort_hip", "REAL"},
                                  {"max_curvature", "REAL"},
                                  {"max_steer_angle", "REAL"}};

TEST(PointColumns, ANewDatabaseHasSchemaVersion5sColumnsFirstInTheirOrderWithTheirTypes) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "results.db").string();
  { ResultStore store(path); }
  const Columns columns = point_columns(path);
  ASSERT_GE(columns.size(), kVersion5Columns.size());
  // Parameters added since come after them.
  EXPECT_EQ(Columns(columns.begin(),
                    columns.begin() + static_cast<std::ptrdiff_t>(kVersion5Columns.size())),
            kVersion5Columns);
  EXPECT_EQ(
      columns.size(),
      4 + spec::point_parameter_names().size());  // + experiment_id, point, values_json, model
}

TEST(PointColumns, ADatabaseWithoutAParametersColumnGainsItWhenOpened) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "results.db").string();
  {
    ResultStore store(path);
    store.create_experiment(testing_support::speed_sweep(2, 1, "before"), "0.1.0");
  }
  // As a database made before the registry's last point parameter was added.
  const std::string newest = spec::point_parameter_names().back();
  execute(path, "ALTER TABLE points DROP COLUMN " + newest);
  ASSERT_NE(point_columns(path).back().first, newest);
  {
    // Points of the controller the parameter applies to (the PD rider's steering_actuation_delay
    // is NULL at an OFC point).
    const core::Parameter* parameter = core::find_parameter(newest);
    ASSERT_NE(parameter, nullptr);
    nlohmann::json after{{"name", "after"},
                         {"model", "sdp"},
                         {"trials", 1},
                         {"sweep", {{"speed_fraction", {0.9, 1.1}}}}};
    if (parameter->controller_only) {
      after["parameters"] = {{"controller", core::to_string(*parameter->controller_only)},
                             {"speed", 2.0}};
    }
    ResultStore store(path);
    store.create_experiment(spec::parse_experiment(after), "0.1.0");
  }
  EXPECT_EQ(point_columns(path).back().first, newest);
  // The earlier experiment's points have NULL there; the later one's their value.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  const std::string query = "SELECT COUNT(*), COUNT(" + newest +
                            ") FROM points GROUP BY experiment_id ORDER BY experiment_id";
  ASSERT_EQ(sqlite3_prepare_v2(db, query.c_str(), -1, &statement, nullptr), SQLITE_OK);
  std::vector<std::vector<std::int64_t>> counts;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    counts.push_back({sqlite3_column_int64(statement, 0), sqlite3_column_int64(statement, 1)});
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  EXPECT_EQ(counts, (std::vector<std::vector<std::int64_t>>{{2, 0}, {2, 2}}));
}

}  // namespace
}  // namespace bikeofc::storage
