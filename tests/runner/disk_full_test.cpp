// A full disk is reported, not waited out: the database on a 2 MB tmpfs fills during a
// sweep; `bikeofc run` exits 1 within seconds saying the disk is full, the database stays
// intact, and after more space `bikeofc resume` completes the sweep with rows
// bit-identical to an undisturbed run. Then the coordinator's write paths one by one
// (CoordinatorDiskFull, issue 28): the disk fills while a sweep, a threshold experiment, a
// boundary experiment or one whose jobs all fail is running, so that its next write (trial,
// threshold, stability or boundary rows, or failed jobs) finds no space; at submission
// (acceptance); and at a start after a clean stop. Each time the fault is reported (status:
// failed, "is full"), nothing stored is lost, nothing false is stored (every row is the
// undisturbed run's), and once there is space the experiment is resumed and ends as the
// undisturbed run did. Needs root (mount); skipped otherwise.

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <thread>

#include "bikeofc/core/build_info.hpp"
#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment.hpp"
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
  // 24,000 rows of about 150 bytes with their index (schema 13: the provenance text is
  // shared, not in each row): more than 2 MB.
  constexpr std::size_t kTrialsPerPoint = 8000;
  constexpr std::size_t kRows = 3 * kTrialsPerPoint;
  nlohmann::json spec{{"name", "disk-full"},
                      {"model", "sdp"},
                      {"trials", kTrialsPerPoint},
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
  EXPECT_LT(before.size(), kRows);

  ASSERT_TRUE(disk.grow(64));
  const CommandResult resumed =
      harness.run_cli({"resume", "1", "--db", database, "--log", log, "--workers", "2", "--domain",
                       std::to_string(harness.domain()), "--quiet"},
                      {}, std::chrono::seconds(90));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output << harness.read_log("services.log");
  EXPECT_EQ(integrity_check(database), "ok");
  const auto rows = trial_rows(database, 1);
  ASSERT_EQ(rows.size(), kRows);
  for (const TrialRow& row : before) {  // what was stored before the disk filled stays as it was
    const auto& after = rows[static_cast<std::size_t>(row.point) * kTrialsPerPoint +
                             static_cast<std::size_t>(row.trial)];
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

// ---- the coordinator's write paths ----------------------------------------------------

/// Checkpoints the WAL away from another connection (so that the coordinator's next write
/// must grow it), retrying while the coordinator writes, then fills the disk to its last
/// byte.
void fill_disk(const std::filesystem::path& disk, const std::string& database) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  int busy = 1;
  for (int attempt = 0; attempt < 200 && busy != 0; ++attempt) {
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA wal_checkpoint(TRUNCATE)", -1, &statement, nullptr);
    busy = sqlite3_step(statement) == SQLITE_ROW ? sqlite3_column_int(statement, 0) : 1;
    sqlite3_finalize(statement);
    if (busy != 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  {
    std::ofstream out(disk / "ballast", std::ios::binary);
    const std::string block(64 * 1024, 'x');
    while (out.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
  }
  for (int i = 0; i < 64; ++i)  // top up a partial block
    std::ofstream(disk / "ballast", std::ios::binary | std::ios::app).write("x", 1);
  sqlite3_close(db);  // not the last connection: the coordinator's stays open
  ASSERT_EQ(busy, 0) << "the WAL could not be checkpointed";
}

/// What an experiment has stored, as an undisturbed run's rows are compared with.
struct StoredResults {
  std::vector<TrialRow> trials;
  std::vector<storage::StoredThreshold> thresholds;
  std::vector<storage::StoredBoundary> boundaries;
  std::vector<std::int64_t> analysed_points;
  std::vector<std::array<std::int64_t, 3>> failed_jobs;  // point, first trial, count
};

StoredResults stored_results(const std::string& database) {
  StoredResults results;
  results.trials = trial_rows(database, 1);
  storage::ResultStore store(database, storage::OpenMode::read_only);
  results.thresholds = store.thresholds(1);
  results.boundaries = store.boundaries(1);
  for (const auto& [point, analysis] : store.stored_analyses(1))
    results.analysed_points.push_back(point);
  for (const storage::FailedJob& job : store.failed_jobs(1))
    results.failed_jobs.push_back({job.point, job.first_trial, job.count});
  return results;
}

/// `part` holds nothing that `whole` does not: each stored row is the undisturbed run's.
template <typename Row>
bool is_part_of(const std::vector<Row>& part, const std::vector<Row>& whole) {
  return std::all_of(part.begin(), part.end(), [&](const Row& row) {
    return std::find(whole.begin(), whole.end(), row) != whole.end();
  });
}

/// A kind of experiment and the write its run makes most.
struct WritePathCase {
  std::string name;
  nlohmann::json spec;
  std::vector<std::string> worker_env;
  std::string final_status;  // of the undisturbed run
};

std::ostream& operator<<(std::ostream& out, const WritePathCase& c) { return out << c.name; }

nlohmann::json sweep_document() { return nlohmann::json::parse(sweep_spec("sweep", 200, 3, 5)); }

std::vector<WritePathCase> write_path_cases() {
  const std::string slow = "BIKEOFC_TESTING_TRIAL_SLEEP_US=10000";
  nlohmann::json threshold{{"name", "threshold"},
                           {"kind", "threshold"},
                           {"model", "sdp"},
                           {"duration", 5},
                           {"dt", 0.01},
                           {"seed", 11},
                           {"parameters", {{"damping", "literal"}}},
                           {"sweep", {{"speed_fraction", {0.95, 1.05}}}},
                           {"threshold",
                            {{"stimulus", "noise"},
                             {"range", {0.005, 0.5}},
                             {"scale", "log"},
                             {"levels", 21},
                             {"target", 0.5},
                             {"trial_budget", 96},
                             {"round_size", 8}}}};
  nlohmann::json boundary{
      {"name", "boundary"},
      {"kind", "boundary"},
      {"model", "sdp"},
      {"dt", 0.005},
      {"parameters", {{"controller", "pd_delay"}, {"subject", "A"}, {"speed", 2.0}}},
      {"sweep", {{"tau3", {0.2, 0.3}}}},
      {"boundary",
       {{"x", {{"parameter", "kb1"}, {"range", {0, 30}}}},
        {"y", {{"parameter", "kb2"}, {"range", {0, 10}}}},
        {"coarse_points", 9},
        {"levels", 2}}}};
  nlohmann::json failing = nlohmann::json::parse(sweep_spec("failing", 600, 1, 1));
  return {
      {"trial_rows", sweep_document(), {slow}, "done"},
      {"threshold_rows", threshold, {slow}, "done"},
      {"boundary_rows", boundary, {"BIKEOFC_TESTING_TRIAL_SLEEP_US=20000"}, "done"},
      // Every trial throws: the only rows are failed jobs (3 attempts each, then recorded).
      {"failed_jobs", failing, {"BIKEOFC_TESTING_FAIL_POINT=0"}, "failed"},
  };
}

/// A coordinator on a small disk with a client on its domain.
class CoordinatorDiskFull : public ::testing::TestWithParam<WritePathCase> {
 protected:
  void SetUp() override {
    if (!disk_.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
    setenv("CYCLONEDDS_URI", (std::string("file://") + BIKEOFC_TEST_DDS_CONFIG).c_str(), 1);
    protocol::DeploymentChoice choice;
    choice.domain = harness_.domain();
    client_.emplace(protocol::resolve_deployment(choice));
  }
  /// The coordinator's status entry of experiment 1 (null before it exists).
  nlohmann::json experiment_status() {
    const protocol::Reply reply =
        client_->call(protocol::RequestKind::status, 0, "", std::chrono::seconds(10));
    EXPECT_EQ(reply.status, protocol::ReplyStatus::ok) << reply.message;
    const nlohmann::json status = nlohmann::json::parse(reply.text);
    for (const auto& entry : status.at("experiments"))
      if (entry.at("id") == 1) return entry;
    return nullptr;
  }
  bool status_is(const std::string& status) {
    const nlohmann::json entry = experiment_status();
    return !entry.is_null() && entry.at("status") == status;
  }
  std::int64_t results_done() {
    const nlohmann::json entry = experiment_status();
    return entry.is_null() ? 0 : entry.at("results_done").get<std::int64_t>();
  }
  std::string domain() const { return std::to_string(harness_.domain()); }

  RunnerHarness harness_;
  SmallDisk disk_{harness_.file("small"), 16};
  std::string database_ = (harness_.file("small") / "paths.db").string();
  std::optional<protocol::CoordinatorClient> client_;
};

TEST_P(CoordinatorDiskFull, TheNextWriteFindsNoSpaceItIsReportedNothingIsLostAndResumeEndsIt) {
  const WritePathCase& path = GetParam();
  const std::string spec_path = harness_.write_file("spec.json", path.spec.dump());
  harness_.start_coordinator(database_, "coordinator.log");
  harness_.start_worker(2, "worker-1.log", path.worker_env);
  harness_.start_worker(2, "worker-2.log", path.worker_env);
  ASSERT_TRUE(client_->wait_for_coordinator(std::chrono::seconds(30)));
  ASSERT_EQ(harness_.run_cli({"submit", spec_path, "--domain", domain()}).exit_code, 0);
  const auto some_stored = [&] {
    return results_done() > 0 || !stored_results(database_).failed_jobs.empty();
  };
  ASSERT_TRUE(wait_until(some_stored, std::chrono::seconds(60)))
      << harness_.read_log("coordinator.log");

  fill_disk(harness_.file("small"), database_);
  const StoredResults at_fill = stored_results(database_);
  // Reported: the experiment fails, saying the disk is full.
  ASSERT_TRUE(wait_until([&] { return status_is("failed"); }, std::chrono::seconds(60)))
      << experiment_status().dump() << harness_.read_log("coordinator.log");
  const std::string message = experiment_status().value("message", "");
  EXPECT_NE(message.find("is full"), std::string::npos) << message;
  std::cout << path.name << ": " << message.substr(0, 160) << "\n";
  EXPECT_EQ(integrity_check(database_), "ok");
  const StoredResults at_failure = stored_results(database_);

  // The undisturbed run of the same spec, with the same workers.
  const std::string reference = harness_.file("reference.db").string();
  const CommandResult clean =
      harness_.run_cli({"run", spec_path, "--db", reference, "--workers", "2", "--domain",
                        std::to_string(harness_.other_domain()), "--quiet"},
                       path.worker_env, std::chrono::seconds(120));
  ASSERT_TRUE(has_status(reference, 1, path.final_status)) << clean.output;
  const StoredResults undisturbed = stored_results(reference);

  // Nothing lost (what was stored at the fill is still there), nothing false (every row is
  // the undisturbed run's).
  EXPECT_TRUE(is_part_of(at_fill.trials, at_failure.trials));
  EXPECT_TRUE(is_part_of(at_failure.trials, undisturbed.trials));
  EXPECT_TRUE(is_part_of(at_fill.failed_jobs, at_failure.failed_jobs));
  EXPECT_TRUE(is_part_of(at_failure.failed_jobs, undisturbed.failed_jobs));
  EXPECT_TRUE(is_part_of(at_fill.analysed_points, at_failure.analysed_points));
  EXPECT_TRUE(is_part_of(at_failure.analysed_points, undisturbed.analysed_points));

  // Space again: resumed, it ends as the undisturbed run did.
  std::filesystem::remove(harness_.file("small") / "ballast");
  const protocol::Reply resumed =
      client_->call(protocol::RequestKind::resume, 1, "", std::chrono::seconds(30));
  ASSERT_EQ(resumed.status, protocol::ReplyStatus::ok) << resumed.message;
  ASSERT_TRUE(wait_until([&] { return has_status(database_, 1, path.final_status); },
                         std::chrono::seconds(120)))
      << experiment_status().dump() << harness_.read_log("coordinator.log");
  EXPECT_EQ(integrity_check(database_), "ok");
  const StoredResults resumed_results = stored_results(database_);
  EXPECT_TRUE(resumed_results.trials == undisturbed.trials);
  EXPECT_EQ(resumed_results.thresholds, undisturbed.thresholds);
  EXPECT_EQ(resumed_results.boundaries, undisturbed.boundaries);
  EXPECT_EQ(resumed_results.analysed_points, undisturbed.analysed_points);
  EXPECT_EQ(resumed_results.failed_jobs, undisturbed.failed_jobs);
}

INSTANTIATE_TEST_SUITE_P(EveryWritePath, CoordinatorDiskFull,
                         ::testing::ValuesIn(write_path_cases()),
                         [](const auto& info) { return info.param.name; });

// Acceptance: a submission on the full disk is refused saying so, nothing of it is stored,
// the coordinator serves on, and the same submission is accepted once there is space.
TEST_F(CoordinatorDiskFull, ASubmissionOnAFullDiskIsRefusedSayingSoAndAcceptedWithSpace) {
  harness_.start_coordinator(database_, "coordinator.log");
  harness_.start_worker(2, "worker.log");
  ASSERT_TRUE(client_->wait_for_coordinator(std::chrono::seconds(30)));
  const std::string spec_path =
      harness_.write_file("spec.json", sweep_spec("accepted-later", 10, 200, 5));
  fill_disk(harness_.file("small"), database_);
  const CommandResult refused = harness_.run_cli({"submit", spec_path, "--domain", domain()});
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find("is full"), std::string::npos) << refused.output;
  EXPECT_TRUE(experiment_status().is_null()) << "nothing of it stored";
  EXPECT_EQ(integrity_check(database_), "ok");
  std::filesystem::remove(harness_.file("small") / "ballast");
  const CommandResult accepted = harness_.run_cli({"submit", spec_path, "--domain", domain()});
  ASSERT_EQ(accepted.exit_code, 0) << accepted.output;
  ASSERT_TRUE(
      wait_until([&] { return has_status(database_, 1, "done"); }, std::chrono::seconds(60)))
      << harness_.read_log("coordinator.log");
  EXPECT_EQ(stored_trials(database_, 1), 2000);
}

// Start-up after a clean stop: the coordinator closed the file last, then the disk filled;
// the next start serves status and keeps every row (persistent WAL: its -wal and -shm stay).
TEST_F(CoordinatorDiskFull, ACoordinatorStoppedCleanlyStartsAgainAfterTheDiskFilled) {
  auto& first = harness_.start_coordinator(database_, "first.log");
  harness_.start_worker(2, "worker.log");
  ASSERT_TRUE(client_->wait_for_coordinator(std::chrono::seconds(30)));
  ASSERT_EQ(harness_
                .run_cli({"submit", harness_.write_file("spec.json", sweep_spec("s", 10, 2, 5)),
                          "--domain", domain()})
                .exit_code,
            0);
  ASSERT_TRUE(
      wait_until([&] { return has_status(database_, 1, "done"); }, std::chrono::seconds(60)));
  const auto rows = trial_rows(database_, 1);
  first.stop();
  {
    std::ofstream out(harness_.file("small") / "ballast", std::ios::binary);
    const std::string block(64 * 1024, 'x');
    while (out.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
  }
  auto& second = harness_.start_coordinator(database_, "second.log");
  ASSERT_TRUE(wait_until([&] { return !experiment_status().is_null() || !second.running(); },
                         std::chrono::seconds(30)))
      << harness_.read_log("second.log");
  ASSERT_TRUE(second.running()) << harness_.read_log("second.log");
  EXPECT_TRUE(status_is("done"));
  EXPECT_TRUE(trial_rows(database_, 1) == rows);
  EXPECT_EQ(integrity_check(database_), "ok");
}

}  // namespace
}  // namespace bikeofc::testing
