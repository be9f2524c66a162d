// `bikeofc run SPEC.json [--db FILE] [--workers N] [--threads-per-worker T] [--domain N] [--new]
// [--format table|json]`: the embedded default. Validates the spec (exit 2 before anything starts),
// starts a coordinator and N local workers of a fresh private deployment (a random name: its DDS
// discovery tag and partitions, protocol/deployment.hpp) on loopback DDS only
// (deploy/cyclonedds-loopback.xml, whatever CYCLONEDDS_URI says; a random domain in
// 100..230 unless given), so that no other run or process meets them; submits every
// experiment of the file, shows progress (a bar on a terminal, a line every 5 s
// otherwise), stops the services cleanly and prints each experiment's per-point table.
// Resume, never redo: an experiment of the file whose spec hash (and core version) matches
// one in FILE is not run again: done, it says "already done: experiment N" and prints that
// one's results; unfinished (interrupted, or failed, e.g. for lack of space), it continues
// that one (it says so); --new submits fresh copies instead.
// `bikeofc resume ID --db FILE` continues one stored experiment the same way.
// The services' logs go to FILE.log. Exit 1 if an experiment failed or was cancelled,
// 130 when interrupted (SIGINT; the experiments resume at the next run).

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include "bikeofc/core/build_info.hpp"
#include "bikeofc/protocol/child_process.hpp"
#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "commands.hpp"
#include "failed_jobs_report.hpp"
#include "json_output.hpp"
#include "progress_rate.hpp"
#include "status_report.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Set by SIGINT (a terminal's Ctrl-C) and SIGTERM. Checked before every blocking call and by
// every wait (the client's, a child's), so that an interrupt stops the run within a fraction of
// a second: the services are in process groups of their own (protocol::ChildProcess) and
// keep running until this process stops them.
std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted = true; }

void catch_interrupts() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

/// @throws protocol::Interrupted once SIGINT or SIGTERM arrived.
void check_interrupt() {
  if (interrupted.load()) throw protocol::Interrupted();
}

struct RunOptions {
  std::string spec_path;
  std::string database_path = "bikeofc.db";
  std::string log_path;
  int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Two slots per core: a worker thread whose job just finished waits a round trip for the
  // next one, and the other thread's job fills that gap. Measured: the 10,000-point stability
  // map (4 ms jobs) in 21.5 s instead of 34.9 s, and 60 s trial sweeps 6% faster
  // (bench/scaling_bench.sh: 2 x 2 against 2 x 1 on 2 cores). Results do not depend on it.
  int threads_per_worker = 2;
  int domain = -1;
  bool quiet = false;
  bool fresh = false;  // --new
  std::string format = "table";
};

struct Progress {
  // In results: trials, or points analysed; `results` says which ("results" for a mix).
  std::int64_t done = 0;
  std::int64_t total = 0;
  std::int64_t failed = 0;
  std::string results;
  std::size_t finished = 0;  // experiments done, failed or cancelled
  std::size_t workers = 0;
  std::map<std::int64_t, std::string> status;
  std::map<std::int64_t, std::string> message;  // why an experiment failed, when known
  // Of the threshold and boundary experiments not finished: their rounds and what converged
  // (progress_text); their results totals are budgets, so no share or ETA is shown.
  std::string adaptive;
};

Progress read_progress(protocol::CoordinatorClient& client, const std::set<std::int64_t>& ids) {
  const protocol::Reply reply =
      client.call(protocol::RequestKind::status, 0, "", std::chrono::seconds(20));
  if (reply.status != protocol::ReplyStatus::ok)
    throw std::runtime_error("coordinator: " + reply.message);
  const auto answer = nlohmann::json::parse(reply.text);
  Progress progress;
  progress.workers = answer.value("workers", std::size_t{0});
  for (const auto& experiment : answer.at("experiments")) {
    const auto id = experiment.at("id").get<std::int64_t>();
    if (!ids.contains(id)) continue;
    namespace key = storage::progress_key;
    progress.done += experiment.value(key::results_done, std::int64_t{0});
    progress.total += experiment.value(key::results_total, std::int64_t{0});
    progress.failed += experiment.value(key::results_failed, std::int64_t{0});
    const std::string results = experiment.value(key::results, "");
    progress.results =
        progress.results.empty() || progress.results == results ? results : "results";
    const std::string status = experiment.value(key::status, "");
    progress.status[id] = status;
    progress.message[id] = experiment.value(key::message, "");
    const bool finished = status == "done" || status == "failed" || status == "cancelled";
    if (finished) ++progress.finished;
    if (!finished && experiment.contains(key::adaptive))
      progress.adaptive += (progress.adaptive.empty() ? "" : "; ") + progress_text(experiment);
  }
  return progress;
}

/// Results done (trials, or points analysed), rate and ETA: a redrawn bar on a terminal, plain
/// lines every 5 s otherwise.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool quiet) : quiet_(quiet), terminal_(isatty(STDERR_FILENO) != 0) {}

  void update(const Progress& progress) {
    const auto now = Clock::now();
    rate_.add(now, progress.done);
    if (quiet_) return;
    const double rate = rate_.per_second().value_or(0.0);
    const double fraction = progress.total > 0 ? static_cast<double>(progress.done) /
                                                     static_cast<double>(progress.total)
                                               : 0;
    const auto seconds_left = rate_.seconds_left(progress.total);
    const std::string eta = seconds_left ? format_duration(*seconds_left) : "?";
    char text[256];
    if (!progress.adaptive.empty()) {  // rounds, not a share of a budget
      if (!terminal_ && now - last_line_ < std::chrono::seconds(5)) return;
      std::snprintf(text, sizeof text, "%s%lld %s, %s, %.0f/s (%zu workers)%s",
                    terminal_ ? "\r" : "progress: ", static_cast<long long>(progress.done),
                    progress.results.c_str(), progress.adaptive.c_str(), rate, progress.workers,
                    terminal_ ? "   " : "\n");
      std::cerr << text << std::flush;
      drawn_ = terminal_;
      last_line_ = now;
      return;
    }
    if (terminal_) {
      constexpr int width = 30;
      const int filled = static_cast<int>(fraction * width);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.append(static_cast<std::size_t>(width - filled), '.');
      std::snprintf(text, sizeof text,
                    "\r[%s] %lld/%lld %s %5.1f%%  %.0f/s  ETA %s  (%zu workers)   ", bar.c_str(),
                    static_cast<long long>(progress.done), static_cast<long long>(progress.total),
                    progress.results.c_str(), fraction * 100, rate, eta.c_str(), progress.workers);
      std::cerr << text << std::flush;
      drawn_ = true;
    } else if (now - last_line_ >= std::chrono::seconds(5)) {
      std::snprintf(text, sizeof text,
                    "progress: %lld/%lld %s (%.1f%%), %.0f %s/s, ETA %s, %zu workers\n",
                    static_cast<long long>(progress.done), static_cast<long long>(progress.total),
                    progress.results.c_str(), fraction * 100, rate, progress.results.c_str(),
                    eta.c_str(), progress.workers);
      std::cerr << text << std::flush;
      last_line_ = now;
    }
  }
  void finish() {
    if (drawn_) std::cerr << "\n";
    drawn_ = false;
  }

 private:
  bool quiet_;
  bool terminal_;
  bool drawn_ = false;
  Clock::time_point last_line_ = Clock::now();
  ProgressRate rate_;
};

std::string log_tail(const std::string& path) {
  std::ifstream file(path);
  std::deque<std::string> lines;
  for (std::string line; std::getline(file, line);) {
    lines.push_back(line);
    if (lines.size() > 15) lines.pop_front();
  }
  std::string text;
  for (const auto& line : lines) text += "  " + line + "\n";
  return text;
}

/// A coordinator and local workers on loopback DDS, stopped cleanly on destruction.
class EmbeddedServices {
 public:
  EmbeddedServices(const RunOptions& options, std::size_t experiments)
      : log_path_(options.log_path.empty() ? options.database_path + ".log" : options.log_path) {
    int domain = options.domain;
    if (domain < 0)
      domain =
          std::uniform_int_distribution<int>(100, 230)(*std::make_unique<std::random_device>());
    // The services inherit the loopback configuration and get the private name: only they
    // and this process have it, whatever the domain.
    const protocol::Deployment deployment =
        protocol::private_run_deployment(static_cast<dds_domainid_t>(domain));
    setenv("CYCLONEDDS_URI", deployment.dds_uri.c_str(), 1);
    const std::vector<std::string> deployment_arguments{"--deployment", deployment.name, "--domain",
                                                        std::to_string(domain)};
    const std::string coordinator_path = protocol::service_binary_path("bikeofc-coordinator");
    const std::string worker_path = protocol::service_binary_path("bikeofc-worker");
    if (!options.quiet) {
      std::cerr << "bikeofc run: " << experiments << " experiment(s), " << options.workers
                << " workers x " << options.threads_per_worker << " threads, DDS domain " << domain
                << ", private deployment " << deployment.name << " (" << deployment.dds_uri
                << "); service logs: " << log_path_ << "\n";
    }
    // The services get SIGTERM (a clean stop) should this process die without stopping them.
    // No other coordinator can have the fresh private identity: no need to listen for one.
    std::vector<std::string> coordinator_argv{coordinator_path, "--db", options.database_path,
                                              "--presence-listen", "0"};
    coordinator_argv.insert(coordinator_argv.end(), deployment_arguments.begin(),
                            deployment_arguments.end());
    coordinator_.emplace(coordinator_argv, log_path_, std::vector<std::string>{}, SIGTERM);
    for (int i = 0; i < options.workers; ++i) {
      std::vector<std::string> worker_argv{worker_path, "--threads",
                                           std::to_string(options.threads_per_worker)};
      worker_argv.insert(worker_argv.end(), deployment_arguments.begin(),
                         deployment_arguments.end());
      workers_.emplace_back(worker_argv, log_path_, std::vector<std::string>{}, SIGTERM);
    }
    try {
      client_.emplace(deployment);
      client_->set_interrupt(&interrupted);
      const auto start_deadline = Clock::now() + std::chrono::seconds(30);
      while (!client_->wait_for_coordinator(std::chrono::milliseconds(100))) {
        if (!coordinator_->running()) fail("the coordinator exited at start");
        if (Clock::now() > start_deadline) fail("the coordinator did not come up within 30 s");
      }
    } catch (const protocol::Interrupted&) {
      stop();  // cleanly, as the destructor would (it does not run for a throwing constructor)
      throw;
    }
  }
  ~EmbeddedServices() { stop(); }

  protocol::CoordinatorClient& client() { return *client_; }
  const std::string& log_path() const { return log_path_; }

  /// Stops the services: SIGTERM to all at once (each leaves the domain cleanly; the
  /// coordinator stores what it has), then SIGKILL whatever still runs after a grace period:
  /// 20 s, or 1 s once interrupted, so that Ctrl-C ends the run within 2 s even while the
  /// coordinator is busy accepting a large spec (it finishes that before it stops). Killing
  /// loses nothing stored: an experiment left accepting is discarded by the next start, and
  /// the next run submits it again. Returns the coordinator's exit code.
  int stop() {
    if (stopped_) return coordinator_code_;
    stopped_ = true;
    const bool hurry = interrupted.load();
    const auto deadline =
        Clock::now() + (hurry ? std::chrono::milliseconds(1000) : std::chrono::seconds(20));
    for (auto& worker : workers_) worker.send_signal(SIGTERM);
    coordinator_->send_signal(SIGTERM);
    const auto left = [&] {
      return std::max(
          std::chrono::milliseconds(0),
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()));
    };
    for (auto& worker : workers_) worker.stop(left());
    coordinator_code_ = coordinator_->stop(left());
    if (hurry && coordinator_code_ == 128 + SIGKILL) {
      std::cerr << "\nthe coordinator did not stop within 1 s of the interrupt and was killed; "
                   "nothing stored is lost\n";
    }
    return coordinator_code_;
  }
  /// Stops the services and throws `message` with the end of the services' log.
  [[noreturn]] void fail(const std::string& message) {
    stop();
    throw std::runtime_error(message + "\nlast lines of " + log_path_ + ":\n" +
                             log_tail(log_path_));
  }
  /// Throws (through fail) if the services died.
  void check_alive() {
    if (!coordinator_->running()) fail("the coordinator exited during the run");
    const bool any_worker = std::any_of(workers_.begin(), workers_.end(),
                                        [](auto& worker) { return worker.running(); });
    if (!any_worker) fail("every worker exited during the run");
  }

 private:
  std::string log_path_;
  std::optional<protocol::ChildProcess> coordinator_;
  std::vector<protocol::ChildProcess> workers_;
  std::optional<protocol::CoordinatorClient> client_;
  bool stopped_ = false;
  int coordinator_code_ = 0;
};

/// The summary of one finished experiment for --format json: its progress object
/// (storage::progress_key) read from the database, with failed_jobs when there are any.
nlohmann::json summary_json(std::int64_t id, const std::string& database_path) {
  storage::ResultStore store(database_path, storage::OpenMode::read_only);
  const auto row = store.reported_experiment(id);
  if (!row) throw std::runtime_error("experiment " + std::to_string(id) + " is not stored");
  nlohmann::json summary = storage::progress_json(*row);
  if (row->results_failed > 0)
    summary[storage::progress_key::failed_jobs] = failed_jobs_json(store.failed_jobs(id));
  return summary;
}

/// Prints the finished experiments' tables (or summaries); exit 1 if one did not end done
/// (`progress` from the coordinator: its status and why; none, as stored, for those that were
/// done before the run).
void print_finished(const std::set<std::int64_t>& ids, const Progress& progress,
                    const RunOptions& options) {
  bool all_done = true;
  nlohmann::json summaries = nlohmann::json::array();
  for (const std::int64_t id : ids) {
    if (is_json_format(options.format)) {
      summaries.push_back(summary_json(id, options.database_path));
    } else {
      if (id != *ids.begin()) std::cout << "\n";
      print_stored_results(id, options.database_path);
    }
    const auto status = progress.status.find(id);
    if (status != progress.status.end() && status->second != "done") {
      all_done = false;
      const auto message = progress.message.find(id);
      std::cerr << "bikeofc run: experiment " << id << " is " << status->second
                << (message == progress.message.end() || message->second.empty()
                        ? ""
                        : ": " + message->second)
                << "\n";
    }
  }
  if (is_json_format(options.format)) print_json_rows(summaries, options.format, std::cout);
  if (!all_done) exit_status() = ExitCode::failure;
}

/// Follows the experiments until each is finished, then prints their tables (or summaries). Exit 1
/// if one did not end done; 130 if interrupted.
void follow(EmbeddedServices& services, const std::set<std::int64_t>& ids,
            const RunOptions& options) {
  ProgressDisplay display(options.quiet);
  Progress progress;
  for (;;) {
    try {
      check_interrupt();
      progress = read_progress(services.client(), ids);
    } catch (const protocol::Interrupted&) {
      display.finish();
      throw;
    }
    display.update(progress);
    if (progress.finished == ids.size()) break;
    services.check_alive();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  display.finish();
  if (const int code = services.stop(); code != 0) {
    std::cerr << "warning: the coordinator exited with status " << code << " (see "
              << services.log_path() << ")\n";
  }
  print_finished(ids, progress, options);
}

/// @throws UsageError for a --db that names no file or lies in a directory that does not exist
/// (the coordinator would only fail to open it, without saying why).
void check_database_path(const std::string& path) {
  if (path.empty()) throw UsageError("--db: must name a file");
  const std::filesystem::path directory = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (directory.empty() || std::filesystem::is_directory(directory, error)) return;
  throw UsageError(
      "--db " + path + ": the directory " + directory.string() +
      (std::filesystem::exists(directory, error) ? " is not a directory" : " does not exist"));
}

/// Asks the coordinator to continue stored experiment `id`. @throws on refusal.
void request_resume(protocol::CoordinatorClient& client, std::int64_t id) {
  const protocol::Reply reply =
      client.call(protocol::RequestKind::resume, id, "", std::chrono::seconds(30));
  if (reply.status == protocol::ReplyStatus::invalid) throw std::invalid_argument(reply.message);
  if (reply.status != protocol::ReplyStatus::ok)
    throw std::runtime_error("coordinator: " + reply.message);
}

/// What each experiment of the file is in the database (ResultStore::same_spec, by spec hash
/// and core version): done already (its results are printed, nothing runs for it), unfinished
/// (this run continues it) or new; all new when the database does not exist yet. A file
/// holding one experiment twice continues it once.
std::vector<storage::ResultStore::SameSpec> same_spec_matches(
    const std::vector<spec::ExperimentSpec>& experiments, const std::string& database_path) {
  std::vector<storage::ResultStore::SameSpec> matches(experiments.size());
  std::error_code error;
  if (!std::filesystem::exists(database_path, error)) return matches;
  storage::ResultStore store(database_path, storage::OpenMode::read_only);
  std::set<std::int64_t> taken;
  for (std::size_t i = 0; i < experiments.size(); ++i) {
    auto same = store.same_spec(experiments[i].hash, core::core_version());
    const auto& row = same.done ? same.done : same.unfinished;
    if (row && taken.insert(row->id).second) matches[i] = std::move(same);
  }
  return matches;
}

/// Runs `body` with SIGINT and SIGTERM caught; an interrupt anywhere in it ends the command
/// with exit code 130 (EmbeddedServices' destructor stops the services cleanly on the way).
template <class Body>
void interruptible(Body&& body) {
  catch_interrupts();
  try {
    check_interrupt();
    body();
  } catch (const protocol::Interrupted&) {
    std::cerr << "\ninterrupted; `bikeofc run` with the same spec and database continues where "
                 "this stopped\n";
    exit_status() = ExitCode::interrupted;
  }
}

void run(const RunOptions& options) {
  // Validate first: a bad spec exits 2 with nothing started and no database created.
  check_database_path(options.database_path);
  const std::string text = read_spec_file(options.spec_path);
  const std::vector<spec::ExperimentSpec> experiments = spec::parse_spec_text(text);
  std::vector<storage::ResultStore::SameSpec> stored(experiments.size());
  if (!options.fresh) stored = same_spec_matches(experiments, options.database_path);

  // Resume, never redo: an experiment of the same spec that is done already is the answer.
  std::set<std::int64_t> done_ids;
  for (const auto& same : stored) {
    if (!same.done) continue;
    const storage::ExperimentRow& row = *same.done;
    std::cerr << "bikeofc run: already done: experiment " << row.id << " (" << row.name << ", "
              << row.results_done << "/" << row.results_total << " "
              << spec::results_noun(row.computation) << " stored, " << row.updated_at
              << "); --new runs a fresh copy\n";
    done_ids.insert(row.id);
  }
  if (done_ids.size() == experiments.size()) {
    print_finished(done_ids, {}, options);
    return;
  }

  check_interrupt();
  EmbeddedServices services(options, experiments.size() - done_ids.size());
  std::set<std::int64_t> ids = done_ids;
  nlohmann::json to_submit = nlohmann::json::array();
  for (std::size_t i = 0; i < experiments.size(); ++i) {
    if (stored[i].done) continue;
    if (!stored[i].unfinished) {
      to_submit.push_back(experiments[i].document);
      continue;
    }
    const storage::ExperimentRow& row = *stored[i].unfinished;
    std::cerr << "bikeofc run: continuing experiment " << row.id << " (" << row.name << ", "
              << storage::to_string(row.status) << ", " << row.results_done << "/"
              << row.results_total << " " << spec::results_noun(row.computation)
              << " stored); --new runs a fresh copy\n";
    // Queued and running experiments resume when the coordinator starts; others on request.
    if (row.status != storage::ExperimentStatus::queued &&
        row.status != storage::ExperimentStatus::running) {
      request_resume(services.client(), row.id);
    }
    ids.insert(row.id);
  }
  if (!to_submit.empty()) {
    // The experiments not resumed, as one file: each keeps its own document (and hash).
    const std::string submitted = to_submit.size() == experiments.size()
                                      ? text
                                      : nlohmann::json{{"experiments", to_submit}}.dump();
    // With --new the coordinator stores copies even of what it holds (this run looked first).
    const protocol::Reply reply = services.client().call(
        protocol::RequestKind::submit, options.fresh ? protocol::kSubmitFreshCopies : 0, submitted,
        std::chrono::minutes(10));
    if (reply.status == protocol::ReplyStatus::invalid) {
      services.stop();
      throw std::invalid_argument("the coordinator refused the spec:\n" + reply.message);
    }
    if (reply.status != protocol::ReplyStatus::ok) services.fail("coordinator: " + reply.message);
    const nlohmann::json answer =
        nlohmann::json::parse(reply.text);  // named: the loop must not outlive it
    for (const auto& id : answer.at("experiments")) ids.insert(id.get<std::int64_t>());
  }
  if (ids.empty()) services.fail("the coordinator accepted no experiment");
  follow(services, ids, options);
}

void resume(const RunOptions& options, std::int64_t id) {
  check_database_path(options.database_path);
  storage::ExperimentStatus status;
  {
    std::error_code error;
    if (!std::filesystem::exists(options.database_path, error)) {
      throw UsageError("--db: no database " + options.database_path);
    }
    storage::ResultStore store(options.database_path, storage::OpenMode::read_only);
    const auto row = store.experiment(id);
    if (!row)
      throw UsageError("no experiment " + std::to_string(id) + " in " + options.database_path);
    if (row->status == storage::ExperimentStatus::done) {
      throw UsageError("experiment " + std::to_string(id) + " is done already");
    }
    status = row->status;
  }
  check_interrupt();
  EmbeddedServices services(options, 1);
  // A queued or running experiment (one whose coordinator was stopped) resumes when the
  // coordinator starts, as in `run`; asking again could find it done already (a short
  // remainder) and fail. Others on request; asking one that resumed anyway is refused as
  // running, which is what we want.
  if (status != storage::ExperimentStatus::queued && status != storage::ExperimentStatus::running) {
    try {
      request_resume(services.client(), id);
    } catch (const std::invalid_argument& error) {
      if (std::string(error.what()).find("running already") == std::string::npos) throw;
    }
  }
  follow(services, {id}, options);
}

void add_service_options(CLI::App* command, RunOptions& options) {
  command->add_option("--db", options.database_path, "Result database (default bikeofc.db)");
  command
      ->add_option("--workers", options.workers, "Local worker processes (default: hardware cores)")
      ->check(CLI::Range(1, 256));
  command
      ->add_option(
          "--threads-per-worker", options.threads_per_worker,
          "Threads (job slots) per worker (default 2: two per core with the default --workers)")
      ->check(CLI::Range(1, 256));
  command
      ->add_option(
          "--domain", options.domain,
          "DDS domain id (default: random in 100..230; the run's private identity keeps it apart "
          "from anything else on the domain)")
      ->check(CLI::Range(0, 232));
  command->add_option("--log", options.log_path,
                      "Service log file (default: the database path + .log)");
  command->add_flag("--quiet", options.quiet, "No progress display");
  add_format_option(*command, options.format, {"table"},
                    "an array, one summary object per experiment; `bikeofc results ID --format "
                    "json` for its points");
}

}  // namespace

void print_stored_results(std::int64_t id, const std::string& database_path) {
  std::error_code error;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
  if (error) throw std::runtime_error("cannot find this executable to print the results");
  std::cout << std::flush;
  protocol::ChildProcess results({self, "results", std::to_string(id), "--db", database_path}, "");
  const auto deadline = Clock::now() + std::chrono::minutes(10);
  std::optional<int> code;
  while (!(code = results.wait_for(std::chrono::milliseconds(50))) && Clock::now() < deadline)
    check_interrupt();  // the destructor stops the child
  if (code != 0) {
    throw std::runtime_error("bikeofc results " + std::to_string(id) + " failed with status " +
                             (code ? std::to_string(*code) : std::string("(timed out)")));
  }
}

void register_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command =
      app.add_subcommand("run", "Run experiments with a local coordinator and workers (embedded)");
  command
      ->add_option("SPEC", options->spec_path,
                   "Experiment spec (JSON; one experiment or {\"experiments\": [...]})")
      ->required();
  add_service_options(command, *options);
  command->add_flag("--new", options->fresh,
                    "Run fresh copies even where the database holds an experiment of the same spec "
                    "(same spec hash and core version), which is otherwise the answer: done, "
                    "\"already done: experiment N\" and its results; unfinished (interrupted, "
                    "failed), continued");
  command->callback([options] { interruptible([&] { run(*options); }); });

  auto resume_options = std::make_shared<RunOptions>();
  auto id = std::make_shared<std::int64_t>(0);
  CLI::App* resume_command = app.add_subcommand(
      "resume", "Continue a stored experiment (interrupted, or failed when the disk was full)");
  resume_command->add_option("ID", *id, "Experiment id")
      ->required()
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 53));
  add_service_options(resume_command, *resume_options);
  auto deployment = std::make_shared<std::string>();
  resume_command->add_option("--deployment", *deployment,
                             "Ask this deployment's coordinator (a service) to resume it, instead "
                             "of running an embedded one on --db");
  resume_command->callback([resume_options, id, deployment, resume_command] {
    if (deployment->empty()) return interruptible([&] { resume(*resume_options, *id); });
    if (resume_command->get_option("--db")->count() > 0)
      throw UsageError("--deployment and --db: give one (the service owns its database)");
    resume_on_deployment(*deployment, *id, 30.0);
  });
}

}  // namespace bikeofc::cli
