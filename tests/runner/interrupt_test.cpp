// Ctrl-C as a terminal sends it (issue 28): SIGINT to the whole foreground process group of
// `bikeofc run`, not to its PID alone. The run must exit 130 within 2 s, its services
// stopped cleanly, and the same command must continue the experiment without computing a
// stored trial again; also while the coordinator is still accepting a large spec.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

/// `bikeofc ARGS...` as a shell runs a job on a terminal: the leader of a new process group
/// (the terminal's foreground group), output appended to a log. Killed with its group on
/// destruction if it still runs.
class TerminalJob {
 public:
  TerminalJob(const std::vector<std::string>& args, const std::vector<std::string>& environment,
              const std::string& log_path) {
    std::vector<std::string> argv{BIKEOFC_TEST_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> arguments;
    for (auto& argument : argv) arguments.push_back(argument.data());
    arguments.push_back(nullptr);
    std::vector<std::string> env = environment;
    for (char** entry = environ; *entry; ++entry) env.emplace_back(*entry);
    std::vector<char*> variables;
    for (auto& variable : env) variables.push_back(variable.data());
    variables.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      const int out = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      dup2(out, STDOUT_FILENO);
      dup2(out, STDERR_FILENO);
      execve(arguments[0], arguments.data(), variables.data());
      _exit(127);
    }
    setpgid(pid_, pid_);
  }
  ~TerminalJob() {
    if (!code_) {
      killpg(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  /// What the terminal does on Ctrl-C: SIGINT to every process of the foreground group.
  void press_ctrl_c() const { ASSERT_EQ(killpg(pid_, SIGINT), 0); }
  /// The exit code (128 + signal if killed by one), or nothing after `timeout`.
  std::optional<int> wait_for(milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (!code_ && Clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      } else {
        std::this_thread::sleep_for(milliseconds(5));
      }
    }
    return code_;
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> code_;
};

std::string read_text(const std::string& path) {
  std::ifstream file(path);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

/// True when every row of `before` is in `after` unchanged (same rowid, point, trial and time).
bool all_still_stored(const std::vector<StoredRowIdentity>& before,
                      const std::vector<StoredRowIdentity>& after) {
  return std::all_of(before.begin(), before.end(), [&](const StoredRowIdentity& row) {
    return std::find(after.begin(), after.end(), row) != after.end();
  });
}

TEST(TerminalInterrupt, CtrlCEndsARunWith130Within2SecondsTenTimesAndEachRerunContinues) {
  RunnerHarness harness;
  constexpr int interrupts = 10;
  constexpr int job_size = 4;
  constexpr int slots = 2;
  const int total = 4 * 150;
  const std::string spec = harness.write_file("spec.json", sweep_spec("ctrl-c", 150, 4, job_size));
  const std::string database = harness.file("sweep.db").string();
  const std::string log = harness.file("run.log").string();
  // 10 ms per trial: 2 slots store about 200 trials/s, so ten short runs leave work over.
  const std::vector<std::string> environment =
      harness.environment({"BIKEOFC_TESTING_TRIAL_SLEEP_US=10000"});
  const std::vector<std::string> args{"run",
                                      spec,
                                      "--db",
                                      database,
                                      "--workers",
                                      "2",
                                      "--threads-per-worker",
                                      "1",
                                      "--domain",
                                      std::to_string(harness.domain()),
                                      "--quiet"};
  std::vector<StoredRowIdentity> stored;
  std::vector<double> exit_seconds;
  for (int run = 0; run < interrupts; ++run) {
    TerminalJob job(args, environment, log);
    const std::int64_t before = static_cast<std::int64_t>(stored.size());
    ASSERT_TRUE(wait_until([&] { return stored_trials(database, 1) >= before + 2 * job_size; },
                           seconds(60)))
        << "run " << run << " stored nothing new:\n"
        << read_text(log);
    const auto pressed = Clock::now();
    job.press_ctrl_c();
    const auto code = job.wait_for(seconds(30));
    const double seconds_to_exit = std::chrono::duration<double>(Clock::now() - pressed).count();
    exit_seconds.push_back(seconds_to_exit);
    ASSERT_TRUE(code.has_value()) << "run " << run << " still runs 30 s after Ctrl-C";
    EXPECT_EQ(*code, 130) << "run " << run << ":\n" << read_text(log);
    EXPECT_LT(seconds_to_exit, 2.0) << "run " << run;
    // Stored rows are never rewritten: each earlier row is still there as it was.
    const std::vector<StoredRowIdentity> now = stored_row_identities(database, 1);
    ASSERT_GE(now.size(), stored.size());
    EXPECT_TRUE(all_still_stored(stored, now)) << "run " << run;
    ASSERT_LT(static_cast<int>(now.size()), total) << "the sweep ended before interrupt " << run;
    stored = now;
  }
  double slowest = 0;
  for (const double s : exit_seconds) slowest = std::max(slowest, s);
  std::cout << "exit 130 after Ctrl-C: slowest " << slowest << " s of " << interrupts << " runs\n";

  const CommandResult last = harness.run_cli(args, {"BIKEOFC_TESTING_TRIAL_SLEEP_US=10000"});
  ASSERT_EQ(last.exit_code, 0) << last.output;
  EXPECT_NE(last.output.find("continuing experiment 1"), std::string::npos) << last.output;
  EXPECT_EQ(storage::ResultStore(database, storage::OpenMode::read_only).experiments().size(), 1u);
  const std::vector<StoredRowIdentity> final_rows = stored_row_identities(database, 1);
  ASSERT_EQ(final_rows.size(), static_cast<std::size_t>(total));
  EXPECT_TRUE(all_still_stored(stored, final_rows));
  // No stored trial computed again: the workers of all eleven runs executed the sweep once,
  // plus at most the jobs in flight at each interrupt (abandoned, never stored).
  const std::int64_t executed = trials_executed_in_log(read_text(database + ".log"));
  std::cout << "trials executed over " << interrupts + 1 << " runs: " << executed << " of " << total
            << "\n";
  EXPECT_GE(executed, total);
  EXPECT_LE(executed, total + interrupts * slots * job_size);
}

TEST(TerminalInterrupt, CtrlCWhileTheCoordinatorAcceptsALargeSpecEndsTheRunWithin2Seconds) {
  RunnerHarness harness;
  const nlohmann::json spec{{"name", "large"},
                            {"model", "sdp"},
                            {"trials", 10},
                            {"duration", 5},
                            {"dt", 0.01},
                            {"seed", 1},
                            {"parameters", {{"noise", 0.015}}},
                            {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, 1000000}}}}}}};
  const std::string spec_path = harness.write_file("spec.json", spec.dump());
  const std::string database = harness.file("large.db").string();
  const std::string log = harness.file("run.log").string();
  TerminalJob job({"run", spec_path, "--db", database, "--workers", "1", "--domain",
                   std::to_string(harness.domain()), "--quiet"},
                  harness.environment(), log);
  // The submit waits (up to 10 minutes) while the coordinator stores the points.
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "accepting"); }, seconds(60)))
      << read_text(log);
  const auto pressed = Clock::now();
  job.press_ctrl_c();
  const auto code = job.wait_for(seconds(30));
  const double seconds_to_exit = std::chrono::duration<double>(Clock::now() - pressed).count();
  std::cout << "exit after Ctrl-C during the submit: " << seconds_to_exit << " s\n";
  ASSERT_TRUE(code.has_value()) << "still runs 30 s after Ctrl-C";
  EXPECT_EQ(*code, 130) << read_text(log);
  EXPECT_LT(seconds_to_exit, 2.0);
  EXPECT_NE(read_text(log).find("interrupted"), std::string::npos) << read_text(log);
}

}  // namespace
}  // namespace bikeofc::testing
