// deploy/slurm/ against a real Slurm (issue 31): a one-node cluster of Debian's slurm-wlm
// and munge on this machine (slurm-lab starts munged, slurmctld and slurmd from a
// generated slurm.conf, the node on 127.0.0.1), sweeps submitted with sbatch by an
// ordinary user (nobody), and every stored trial compared, bit for bit, with `bikeofc run`
// of the same spec. Needs root to start slurmd; skips, saying why, without it or without
// the packages (scripts/setup installs them).

#include <gtest/gtest.h>
#include <pwd.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kUser = "nobody";
constexpr int kSkipped = 77;  // slurm-lab's "cannot run here"

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The test's Slurm cluster and the ordinary user's submit directory, with a bin/ of the
/// build's three programs (as an installation would have them).
class SlurmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const passwd* user = ::getpwnam(kUser);
    if (!user) GTEST_SKIP() << "no user " << kUser << " to submit as";
    // The temporary directory is the test's own (0700): the user's jobs must traverse it.
    fs::permissions(harness_.file(""), fs::perms::owner_all | fs::perms::group_read |
                                           fs::perms::group_exec | fs::perms::others_read |
                                           fs::perms::others_exec);
    lab_ = harness_.file("slurm");
    // Ports of its own, from the domain this test holds: concurrent tests never share them.
    const std::string port = std::to_string(20000 + 2 * harness_.domain());
    const CommandResult started =
        run({"/usr/bin/env", "SLURM_LAB_PORT=" + port, kLab, "start", lab_.string()}, "lab-start");
    if (started.exit_code == kSkipped) GTEST_SKIP() << started.output;
    ASSERT_EQ(started.exit_code, 0) << started.output;
    lab_started_ = true;

    // The user's jobs run copies, laid out as an installation has them: the checkout may sit
    // where the user cannot read it (under a 0700 directory, as `mktemp -d` makes one).
    deploy_ = harness_.file("deploy");
    fs::copy(BIKEOFC_TEST_DEPLOY_DIR, deploy_, fs::copy_options::recursive);
    submit_ = harness_.file("submit");
    fs::create_directories(submit_ / "bin");
    for (const char* program : {BIKEOFC_TEST_CLI, BIKEOFC_TEST_COORDINATOR, BIKEOFC_TEST_WORKER}) {
      fs::copy_file(program, submit_ / "bin" / fs::path(program).filename());
    }
    ASSERT_EQ(::chown(submit_.c_str(), user->pw_uid, user->pw_gid), 0);
  }

  void TearDown() override {
    if (!lab_started_) return;
    if (HasFailure()) {
      for (const auto& entry : fs::directory_iterator(submit_)) {
        if (entry.path().extension() == ".out") {
          std::cerr << "---- " << entry.path() << "\n" << read_text(entry.path());
        }
      }
      const fs::path run = submit_ / "sweep.db.slurm";
      if (fs::exists(run)) {
        for (const auto& entry : fs::directory_iterator(run)) {
          if (entry.path().extension() == ".log") {
            std::cerr << "---- " << entry.path() << "\n" << read_text(entry.path());
          }
        }
      }
      for (const char* log : {"slurmctld.log", "slurmd.log"}) {
        std::cerr << "---- " << log << "\n" << read_text(lab_ / "log" / log);
      }
    }
    const CommandResult stopped = run({kLab, "stop", lab_.string()}, "lab-stop");
    EXPECT_EQ(stopped.exit_code, 0) << stopped.output;
  }

  /// Runs a program to completion, its output logged as `log_name`.
  CommandResult run(const std::vector<std::string>& argv, const std::string& log_name,
                    std::chrono::seconds timeout = 120s) {
    auto& child = harness_.start_child(argv, log_name + ".log");
    CommandResult result;
    const auto code = child.wait_for(timeout);
    result.exit_code = code ? *code : child.kill_now();
    result.output = harness_.read_log(log_name + ".log");
    return result;
  }

  /// A Slurm command as the ordinary user, in the submit directory, with a clean
  /// environment: what a user's shell would have.
  CommandResult as_user(const std::vector<std::string>& command, const std::string& log_name,
                        std::chrono::seconds timeout = 120s,
                        const std::vector<std::string>& extra_env = {}) {
    std::vector<std::string> argv{"/usr/sbin/runuser",
                                  "-u",
                                  kUser,
                                  "--",
                                  "/usr/bin/env",
                                  "-i",
                                  "-C",
                                  submit_.string(),
                                  "PATH=/usr/bin:/bin:/usr/sbin:/sbin",
                                  "HOME=" + submit_.string(),
                                  "SLURM_CONF=" + (lab_ / "slurm.conf").string(),
                                  "BIKEOFC_BIN_DIR=" + (submit_ / "bin").string(),
                                  "BIKEOFC_DEPLOY_DIR=" + deploy_.string(),
                                  "BIKEOFC_DOMAIN=" + std::to_string(harness_.domain())};
    argv.insert(argv.end(), extra_env.begin(), extra_env.end());
    argv.insert(argv.end(), command.begin(), command.end());
    return run(argv, log_name, timeout);
  }

  /// sbatch as the user: the job id (0 if it was refused).
  std::int64_t sbatch(const std::vector<std::string>& arguments, const std::string& log_name,
                      const std::vector<std::string>& extra_env = {}) {
    std::vector<std::string> command{"sbatch", "--parsable"};
    command.insert(command.end(), arguments.begin(), arguments.end());
    const CommandResult submitted = as_user(command, log_name, 120s, extra_env);
    EXPECT_EQ(submitted.exit_code, 0) << submitted.output;
    std::smatch id;
    return std::regex_search(submitted.output, id, std::regex("^([0-9]+)"))
               ? std::stoll(id[1].str())
               : 0;
  }

  /// The job's state as squeue shows it ("" once it has left the queue).
  std::string job_state(std::int64_t job) {
    const CommandResult queue = as_user({"squeue", "-h", "-j", std::to_string(job), "-o", "%T"},
                                        "squeue-" + std::to_string(++queries_));
    std::string state = queue.exit_code == 0 ? queue.output : "";
    while (!state.empty() && std::isspace(static_cast<unsigned char>(state.back())))
      state.pop_back();
    return state;
  }

  // Once a second: each look is runuser (a PAM session) and an squeue RPC to slurmctld, whose
  // job states change on Slurm's scale of seconds; at 50 ms, waiting out a one-minute limit
  // cost 27 s of CPU (15 of them in the kernel), the CPU that the rest of CI shares.
  static constexpr std::chrono::milliseconds kSlurmLook{1000};
  bool wait_until_gone(std::int64_t job, std::chrono::seconds timeout) {
    return wait_until([&] { return job_state(job).empty(); }, timeout, kSlurmLook);
  }

  std::string write_spec(const std::string& name, const std::string& text) {
    const fs::path path = submit_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  std::string script(const std::string& name) const { return (deploy_ / "slurm" / name).string(); }
  std::string database() const { return (submit_ / "sweep.db").string(); }

  static constexpr const char* kLab = BIKEOFC_TEST_SLURM_LAB;
  RunnerHarness harness_;
  fs::path lab_, submit_, deploy_;
  bool lab_started_ = false;
  int queries_ = 0;
};

// A sweep submitted with sbatch runs on the allocation, ends cleanly once it is done (exit
// 0, no step left), and stores exactly the trials `bikeofc run` stores.
TEST_F(SlurmTest, SweepOnAnAllocationStoresTheTrialsOfBikeofcRun) {
  const std::string spec = write_spec("spec.json", sweep_spec("slurm-sweep", 48, 4, 8, 11));
  // Waited for here rather than with sbatch --wait, which polls ever more slowly.
  const std::int64_t job = sbatch({"-N", "1", "-c", "2", "-o", "slurm-%j.out",
                                   script("bikeofc-sweep.sbatch"), "spec.json", "sweep.db"},
                                  "sbatch-sweep");
  ASSERT_GT(job, 0);
  ASSERT_TRUE(wait_until_gone(job, 120s));
  const CommandResult finished =
      as_user({"scontrol", "show", "job", "-o", std::to_string(job)}, "scontrol-sweep");
  EXPECT_NE(finished.output.find("JobState=COMPLETED"), std::string::npos) << finished.output;
  EXPECT_NE(finished.output.find("ExitCode=0:0"), std::string::npos) << finished.output;
  const std::string out = read_text(submit_ / ("slurm-" + std::to_string(job) + ".out"));
  EXPECT_NE(out.find("experiment 1: done"), std::string::npos) << out;

  const std::vector<TrialRow> rows = trial_rows(database(), 1);
  ASSERT_EQ(rows.size(), 4u * 48u);
  EXPECT_TRUE(rows == reference_rows(harness_, spec, "reference.db"));
}

// Stopped as --time expiry and preemption stop it (SIGTERM to every process, SIGKILL
// KillWait seconds later: scancel sends the same), a sweep keeps what it stored; a second
// sbatch of the same line continues it, a job of bikeofc-workers.sbatch adds workers to
// it meanwhile and leaves when the sweep's job goes, and `bikeofc resume` finishes it: the
// trials are those of an undisturbed `bikeofc run`.
TEST_F(SlurmTest, StoppedSweepContinuesWithAddedWorkersAndResume) {
  // 10,000 trials of 20 s at dt 0.002 (10,000 control intervals each, some 2.5 ms of CPU):
  // about 25 s of one core, so that both stops come well before the end.
  nlohmann::json spec_json = nlohmann::json::parse(sweep_spec("slurm-stopped", 2500, 4, 10, 23));
  spec_json["duration"] = 20;
  spec_json["dt"] = 0.002;
  const std::string spec = write_spec("spec.json", spec_json.dump(2));
  const std::int64_t total = 10000;
  const std::vector<std::string> sweep_line{
      "-N",        "1",       "-c", "1", "-o", "slurm-%j.out", script("bikeofc-sweep.sbatch"),
      "spec.json", "sweep.db"};

  const std::int64_t first = sbatch(sweep_line, "sbatch-first");
  ASSERT_GT(first, 0);
  ASSERT_TRUE(wait_until([&] { return stored_trials(database(), 1) >= 100; }, 90s))
      << "no trials stored by job " << first;
  // More workers, as a job array of one task (the test's node has two cores).
  const std::int64_t helpers = sbatch({"--array=1-1", "-N", "1", "-c", "1", "-o", "slurm-%A_%a.out",
                                       script("bikeofc-workers.sbatch"), "sweep.db"},
                                      "sbatch-workers");
  ASSERT_GT(helpers, 0);
  const fs::path coordinator_log =
      submit_ / "sweep.db.slurm" / ("coordinator-" + std::to_string(first) + ".log");
  ASSERT_TRUE(wait_until(
      [&] {
        static const std::regex joined(" joined with ");
        const std::string log = read_text(coordinator_log);
        return std::distance(std::sregex_iterator(log.begin(), log.end(), joined),
                             std::sregex_iterator()) >= 2;
      },
      60s))
      << read_text(coordinator_log);
  const std::int64_t before_stop = stored_trials(database(), 1);

  ASSERT_EQ(as_user({"scancel", std::to_string(first)}, "scancel-first").exit_code, 0);
  ASSERT_TRUE(wait_until_gone(first, 60s));
  // The added workers leave with the sweep's job.
  EXPECT_TRUE(wait_until_gone(helpers, 60s));
  const std::int64_t after_first = stored_trials(database(), 1);
  EXPECT_GE(after_first, before_stop);
  ASSERT_LT(after_first, total) << "the sweep finished before it could be stopped";
  const std::string first_out = read_text(submit_ / ("slurm-" + std::to_string(first) + ".out"));
  EXPECT_NE(first_out.find("stopped"), std::string::npos) << first_out;

  // The same sbatch line continues the sweep (the coordinator resumes it: no resubmission).
  const std::int64_t second = sbatch(sweep_line, "sbatch-second");
  ASSERT_GT(second, 0);
  ASSERT_TRUE(wait_until([&] { return stored_trials(database(), 1) >= after_first + 100; }, 90s));
  ASSERT_EQ(as_user({"scancel", std::to_string(second)}, "scancel-second").exit_code, 0);
  ASSERT_TRUE(wait_until_gone(second, 60s));
  const std::string second_out = read_text(submit_ / ("slurm-" + std::to_string(second) + ".out"));
  EXPECT_NE(second_out.find("continuing experiments 1"), std::string::npos) << second_out;
  const auto stopped = read_experiment(database(), 1);
  ASSERT_TRUE(stopped);
  ASSERT_LT(stopped->results_done, total) << "the sweep finished before it could be stopped";
  EXPECT_NE(stopped->status, storage::ExperimentStatus::done);

  // What the user does on a login node (or any machine) with the stored state.
  const std::vector<TrialRow> reference = reference_rows(harness_, spec, "reference.db");
  const CommandResult resumed =
      harness_.run_cli({"resume", "1", "--db", database(), "--workers", "2", "--domain",
                        std::to_string(harness_.other_domain()), "--quiet"},
                       {}, 180s);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const std::vector<TrialRow> rows = trial_rows(database(), 1);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(total));
  EXPECT_TRUE(rows == reference);
}

// --time expiry itself: slurmctld ends the job at its one-minute limit (SIGTERM, then
// SIGKILL after KillWait), the state is stored, and `bikeofc resume` finishes the sweep
// with the trials of an undisturbed run. The job's workers are slowed down (0.4 s per
// trial, the workers' testing knob) so that the minute ends mid-sweep; the resume runs at
// full speed.
TEST_F(SlurmTest, TimeLimitStopsTheSweepAndResumeFinishesIt) {
  const std::string spec = write_spec("spec.json", sweep_spec("slurm-time", 100, 4, 5, 31));
  const std::int64_t total = 400;
  const std::int64_t job = sbatch({"--time=1", "-N", "1", "-c", "1", "-o", "slurm-%j.out",
                                   script("bikeofc-sweep.sbatch"), "spec.json", "sweep.db"},
                                  "sbatch-timed", {"BIKEOFC_TESTING_TRIAL_SLEEP_US=400000"});
  ASSERT_GT(job, 0);
  ASSERT_TRUE(wait_until_gone(job, 180s));
  const CommandResult ended =
      as_user({"scontrol", "show", "job", "-o", std::to_string(job)}, "scontrol-timed");
  EXPECT_NE(ended.output.find("JobState=TIMEOUT"), std::string::npos) << ended.output;
  const std::string out = read_text(submit_ / ("slurm-" + std::to_string(job) + ".out"));
  EXPECT_NE(out.find("stopped"), std::string::npos) << out;
  const auto stopped = read_experiment(database(), 1);
  ASSERT_TRUE(stopped);
  EXPECT_GT(stopped->results_done, 0);
  ASSERT_LT(stopped->results_done, total) << "the sweep finished inside its minute";

  const CommandResult resumed =
      harness_.run_cli({"resume", "1", "--db", database(), "--workers", "2", "--domain",
                        std::to_string(harness_.other_domain()), "--quiet"},
                       {}, 120s);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const std::vector<TrialRow> rows = trial_rows(database(), 1);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(total));
  EXPECT_TRUE(rows == reference_rows(harness_, spec, "reference.db"));
}

}  // namespace
}  // namespace bikeofc::testing
