#include "runner_harness.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace bikeofc::testing {

DomainLease::DomainLease(const std::string& test_name) {
  const std::size_t start =
      (std::hash<std::string>{}(test_name) ^ static_cast<std::size_t>(getpid()) * 2654435761u) %
      230;
  for (std::size_t offset = 0; offset < 230; ++offset) {
    const int id = static_cast<int>((start + offset) % 230) + 1;
    const std::string path = "/tmp/bikeofc-test-domain-" + std::to_string(id) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      id_ = id;
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain id for the test");
}

DomainLease::~DomainLease() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "bikeofc-runner-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string current_test_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

double peak_rss_megabytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.starts_with("VmHWM:")) return std::stod(line.substr(6)) / 1024.0;
  }
  return -1;
}

RunnerHarness::RunnerHarness()
    : domain_(current_test_name()), other_domain_(current_test_name() + "#reference") {}

RunnerHarness::~RunnerHarness() {
  for (auto& child : children_) child.kill_now();  // by PID; reaps
  if (::testing::Test::HasFailure()) {
    std::cerr << "---- DDS domains " << domain_.id() << " and " << other_domain_.id()
              << ", directory " << dir_.path() << "\n";
    for (const std::string& log : logs_) {
      std::cerr << "---- " << log << ":\n" << read_log(log) << "\n";
    }
  }
}

std::string RunnerHarness::write_file(const std::string& name, const std::string& text) const {
  const auto path = file(name);
  std::ofstream(path) << text;
  return path.string();
}

std::vector<std::string> RunnerHarness::environment(const std::vector<std::string>& extra) const {
  std::vector<std::string> env{std::string("CYCLONEDDS_URI=file://") + BIKEOFC_TEST_DDS_CONFIG};
  env.insert(env.end(), extra.begin(), extra.end());
  return env;
}

std::string RunnerHarness::log_path(const std::string& log_name) {
  if (std::find(logs_.begin(), logs_.end(), log_name) == logs_.end()) logs_.push_back(log_name);
  return file(log_name).string();
}

protocol::ChildProcess& RunnerHarness::start_coordinator(
    const std::string& database, const std::string& log_name,
    const std::vector<std::string>& extra_env) {
  return children_.emplace_back(std::vector<std::string>{BIKEOFC_TEST_COORDINATOR, "--db", database,
                                                         "--domain", std::to_string(domain())},
                                log_path(log_name), environment(extra_env));
}

protocol::ChildProcess& RunnerHarness::start_worker(int threads, const std::string& log_name,
                                                    const std::vector<std::string>& extra_env) {
  return children_.emplace_back(
      std::vector<std::string>{BIKEOFC_TEST_WORKER, "--threads", std::to_string(threads),
                               "--domain", std::to_string(domain())},
      log_path(log_name), environment(extra_env));
}

protocol::ChildProcess& RunnerHarness::start_cli(const std::vector<std::string>& args,
                                                 const std::string& log_name,
                                                 const std::vector<std::string>& extra_env) {
  std::vector<std::string> argv{BIKEOFC_TEST_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  return children_.emplace_back(argv, log_path(log_name), environment(extra_env));
}

protocol::ChildProcess& RunnerHarness::start_child(const std::vector<std::string>& argv,
                                                   const std::string& log_name,
                                                   const std::vector<std::string>& extra_env) {
  return children_.emplace_back(argv, log_path(log_name), environment(extra_env));
}

CommandResult RunnerHarness::run_cli(const std::vector<std::string>& args,
                                     const std::vector<std::string>& extra_env,
                                     std::chrono::seconds timeout) {
  static int counter = 0;
  const std::string log_name = "cli-" + std::to_string(++counter) + ".log";
  std::vector<std::string> argv{BIKEOFC_TEST_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  auto& child = children_.emplace_back(argv, log_path(log_name), environment(extra_env));
  CommandResult result;
  const auto code = child.wait_for(timeout);
  result.exit_code = code ? *code : child.kill_now();
  result.output = read_log(log_name);
  return result;
}

std::string RunnerHarness::read_log(const std::string& log_name) const {
  std::ifstream in(file(log_name));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout,
                std::chrono::milliseconds interval) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(interval);
  }
  return true;
}

std::optional<storage::ExperimentRow> read_experiment(const std::string& database,
                                                      std::int64_t id) {
  if (!std::filesystem::exists(database)) return std::nullopt;
  try {
    storage::ResultStore store(database);
    return store.experiment(id);
  } catch (const std::exception&) {
    return std::nullopt;  // e.g. busy while the coordinator creates the schema
  }
}

namespace {

/// A read-only connection for checks that the ResultStore API does not offer (rowids).
class Database {
 public:
  explicit Database(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      throw std::runtime_error("cannot open " + path);
    }
    sqlite3_busy_timeout(db_, 5000);
  }
  ~Database() { sqlite3_close(db_); }
  sqlite3* get() const { return db_; }

 private:
  sqlite3* db_ = nullptr;
};

}  // namespace

std::vector<TrialRow> trial_rows(const std::string& database, std::int64_t experiment_id) {
  storage::ResultStore store(database);
  std::vector<TrialRow> rows;
  for (const storage::StoredTrial& t : store.trials(experiment_id)) {
    rows.push_back(TrialRow{t.point, t.trial, t.seed, t.result, t.core_version, t.build_flags});
  }
  return rows;
}

std::vector<StoredRowIdentity> stored_row_identities(const std::string& database,
                                                     std::int64_t experiment_id) {
  Database db(database);
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db.get(),
                     "SELECT r.rowid, r.point, r.trial, p.stored_at FROM trial_rows r "
                     "JOIN provenance p ON p.id = r.provenance_id WHERE r.experiment_id = ? "
                     "ORDER BY r.point, r.trial",
                     -1, &statement, nullptr);
  sqlite3_bind_int64(statement, 1, experiment_id);
  std::vector<StoredRowIdentity> rows;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    rows.push_back({sqlite3_column_int64(statement, 0), sqlite3_column_int64(statement, 1),
                    sqlite3_column_int64(statement, 2),
                    reinterpret_cast<const char*>(sqlite3_column_text(statement, 3))});
  }
  sqlite3_finalize(statement);
  return rows;
}

std::string sweep_spec(const std::string& name, int trials, int points, int job_size, int seed,
                       double noise) {
  nlohmann::json spec{{"name", name},
                      {"model", "sdp"},
                      {"trials", trials},
                      {"duration", 5},
                      {"dt", 0.01},
                      {"seed", seed},
                      {"job_size", job_size},
                      {"parameters", {{"noise", noise}, {"damping", "literal"}}},
                      {"sweep", {{"speed_fraction", {{"linspace", {0.95, 1.05, points}}}}}},
                      {"combine", "grid"}};
  return spec.dump(2);
}

bool has_status(const std::string& database, std::int64_t id, const std::string& status) {
  const auto row = read_experiment(database, id);
  return row && storage::to_string(row->status) == status;
}

std::int64_t stored_trials(const std::string& database, std::int64_t id) {
  const auto row = read_experiment(database, id);
  return row ? row->results_done : 0;
}

std::vector<TrialRow> reference_rows(RunnerHarness& harness, const std::string& spec_path,
                                     const std::string& db_name, int workers) {
  const std::string database = harness.file(db_name).string();
  const CommandResult run =
      harness.run_cli({"run", spec_path, "--db", database, "--workers", std::to_string(workers),
                       "--domain", std::to_string(harness.other_domain()), "--quiet"});
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return trial_rows(database, 1);
}

void storm_of_kills(RunnerHarness& harness, const std::string& spec, const std::string& database,
                    std::int64_t total, const std::vector<std::string>& worker_env, unsigned seed) {
  protocol::ChildProcess* coordinator = &harness.start_coordinator(database, "coordinator-0.log");
  std::vector<protocol::ChildProcess*> workers;
  for (int i = 0; i < 3; ++i)
    workers.push_back(&harness.start_worker(1, "worker-" + std::to_string(i) + ".log", worker_env));
  ASSERT_EQ(
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())}).exit_code, 0);
  std::mt19937 random(seed);
  int worker_kills = 0, coordinator_kills = 0;
  while (worker_kills < 20 || coordinator_kills < 5) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    ASSERT_LT(stored_trials(database, 1), total)
        << "the storm must land during the sweep (" << worker_kills << " worker and "
        << coordinator_kills << " coordinator kills)";
    if (worker_kills < 20) {
      const std::size_t victim = random() % workers.size();
      workers[victim]->kill_now();
      workers[victim] =
          &harness.start_worker(1, "worker-r" + std::to_string(worker_kills) + ".log", worker_env);
      ++worker_kills;
    }
    if (coordinator_kills < 5 && worker_kills % 4 == 0) {
      coordinator->kill_now();
      coordinator = &harness.start_coordinator(
          database, "coordinator-" + std::to_string(++coordinator_kills) + ".log");
    }
  }
}

std::int64_t trials_executed_in_log(const std::string& log_text) {
  static const std::regex pattern("stopping: executed ([0-9]+) trials");
  std::int64_t total = 0;
  for (auto it = std::sregex_iterator(log_text.begin(), log_text.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    total += std::stoll((*it)[1].str());
  }
  return total;
}

}  // namespace bikeofc::testing
