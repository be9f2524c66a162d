// A full disk is reported, not waited out: the database on a 2 MB tmpfs fills during a
// sweep; `bikeofc run` exits 1 within seconds saying the disk is full, the database stays
// intact, and after more space `bikeofc resume` completes the sweep with rows
// bit-identical to an undisturbed run. Needs root (mount); skipped otherwise.

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "bikeofc/core/build_info.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

/// A tmpfs of `megabytes` at `path`, unmounted on destruction.
class SmallDisk {
 public:
  SmallDisk(const std::filesystem::path& path, int megabytes) : path_(path) {
    std::filesystem::create_directories(path);
    const std::string options = "size=" + std::to_string(megabytes) + "m";
    mounted_ = mount("tmpfs", path.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) umount2(path_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  bool grow(int megabytes) const {
    const std::string options = "size=" + std::to_string(megabytes) + "m";
    return mount("tmpfs", path_.c_str(), "tmpfs", MS_REMOUNT, options.c_str()) == 0;
  }

 private:
  std::filesystem::path path_;
  bool mounted_ = false;
};

/// A service log's timestamp, "2026-12-15T21:05:36.596" (UTC), as a time point.
std::chrono::system_clock::time_point log_time(const std::string& stamp) {
  std::tm utc{};
  strptime(stamp.substr(0, 19).c_str(), "%Y-%m-%dT%H:%M:%S", &utc);
  const auto whole = std::chrono::system_clock::from_time_t(timegm(&utc));
  return whole + std::chrono::milliseconds(std::stoi(stamp.substr(20, 3)));
}

std::string integrity_check(const std::string& database) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &statement, nullptr);
  std::string answer = sqlite3_step(statement) == SQLITE_ROW
                           ? reinterpret_cast<const char*>(sqlite3_column_text(statement, 0))
                           : "no answer";
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return answer;
}

TEST(RunnerIntegrity, AFullDiskFailsTheRunWithinSecondsAndResumeCompletesIt) {
  RunnerHarness harness;
  SmallDisk disk(harness.file("small"), 2);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  // 12,000 rows of about 300 bytes with their index: more than 2 MB.
  nlohmann::json spec{{"name", "disk-full"},
                      {"model", "sdp"},
                      {"trials", 4000},
                      {"duration", 1},
                      {"dt", 0.01},
                      {"seed", 5},
                      {"job_size", 100},
                      {"parameters", {{"noise", 0.015}}},
                      {"sweep", {{"speed_fraction", {{"linspace", {0.95, 1.05, 3}}}}}}};
  const std::string spec_path = harness.write_file("spec.json", spec.dump());
  const std::string database = (harness.file("small") / "sweep.db").string();
  const std::string log = harness.file("services.log").string();
  const CommandResult run =
      harness.run_cli({"run", spec_path, "--db", database, "--log", log, "--workers", "2",
                       "--domain", std::to_string(harness.domain()), "--quiet"},
                      {}, std::chrono::seconds(90));
  const auto exited = std::chrono::system_clock::now();
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("full"), std::string::npos) << run.output;
  const std::string service_log = harness.read_log("services.log");
  // From the first failed write to the run's exit: the log's timestamps.
  std::smatch failed;
  ASSERT_TRUE(std::regex_search(
      service_log, failed,
      std::regex("([0-9:T.-]+)Z coordinator: experiment 1 \\(disk-full\\) failed")))
      << service_log;
  EXPECT_NE(service_log.find("full"), std::string::npos);
  const double seconds_to_exit =
      std::chrono::duration<double>(exited - log_time(failed[1].str())).count();
  std::cout << "run exited " << seconds_to_exit << " s after the experiment failed\n";
  EXPECT_LT(seconds_to_exit, 10.0);
  EXPECT_EQ(integrity_check(database), "ok");
  const auto before = trial_rows(database, 1);
  EXPECT_LT(before.size(), 12000u);

  ASSERT_TRUE(disk.grow(64));
  const CommandResult resumed =
      harness.run_cli({"resume", "1", "--db", database, "--log", log, "--workers", "2", "--domain",
                       std::to_string(harness.domain()), "--quiet"},
                      {}, std::chrono::seconds(90));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output << harness.read_log("services.log");
  EXPECT_EQ(integrity_check(database), "ok");
  const auto rows = trial_rows(database, 1);
  ASSERT_EQ(rows.size(), 12000u);
  for (const TrialRow& row : before) {  // what was stored before the disk filled stays as it was
    const auto& after = rows[static_cast<std::size_t>(row.point * 4000 + row.trial)];
    ASSERT_EQ(after, row);
  }
  const std::string reference = harness.file("reference.db").string();
  const CommandResult clean =
      harness.run_cli({"run", spec_path, "--db", reference, "--workers", "2", "--domain",
                       std::to_string(harness.other_domain()), "--quiet"});
  ASSERT_EQ(clean.exit_code, 0) << clean.output;
  EXPECT_TRUE(rows == trial_rows(reference, 1));
}

// The coordinator starts on a full disk, also with an experiment left accepting (which it
// would discard, a write), says so, and serves: status answers, nothing stored is lost.
TEST(RunnerIntegrity, ACoordinatorStartsOnAFullDiskAndSaysSo) {
  RunnerHarness harness;
  SmallDisk disk(harness.file("small"), 2);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  const std::string database = (harness.file("small") / "full.db").string();
  {
    storage::ResultStore store(database);
    const auto spec = spec::parse_spec_text(sweep_spec("queued", 10, 2, 5));
    store.create_experiment(spec.at(0), core::core_version());
    store.create_experiment(spec.at(0), core::core_version());
  }
  // A reader kept open, as the CLI's or the dashboard's would be: the WAL and its index stay
  // as the disk filled around them.
  sqlite3* reader = nullptr;
  ASSERT_EQ(sqlite3_open(database.c_str(), &reader), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(reader, "UPDATE experiments SET status = 'accepting' WHERE id = 2",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  {  // Fill the disk to the last block.
    std::FILE* filler = std::fopen((harness.file("small") / "filler").c_str(), "wb");
    ASSERT_NE(filler, nullptr);
    const std::string block(4096, 'x');
    while (std::fwrite(block.data(), 1, block.size(), filler) == block.size() &&
           std::fflush(filler) == 0) {
    }
    std::fclose(filler);
  }
  auto& coordinator = harness.start_coordinator(database, "coordinator.log");
  ASSERT_TRUE(wait_until(
      [&] {
        return harness.read_log("coordinator.log").find("starting without space to write") !=
                   std::string::npos ||
               !coordinator.running();
      },
      std::chrono::seconds(30)))
      << harness.read_log("coordinator.log");
  ASSERT_TRUE(coordinator.running()) << harness.read_log("coordinator.log");
  EXPECT_NE(harness.read_log("coordinator.log").find("is full"), std::string::npos)
      << harness.read_log("coordinator.log");
  const CommandResult status =
      harness.run_cli({"status", "--domain", std::to_string(harness.domain()), "--format", "json"});
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("\"queued\""), std::string::npos) << status.output;
  coordinator.stop();
  sqlite3_close(reader);
  EXPECT_EQ(integrity_check(database), "ok");
}

}  // namespace
}  // namespace bikeofc::testing
