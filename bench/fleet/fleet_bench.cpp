// A fleet bench that needs no fleet (issue 31): one real bikeofc-coordinator loaded as a
// fleet of worker cores would load it. Simulated worker slots (simulated_worker.hpp: real
// DDS participants, the real protocol, results of the real size) run in a few processes
// on loopback DDS, each slot taking as long per job as a core at --rate trials/s. Reports,
// over a measuring window after a warm-up: the trials/s offered (slots x rate), returned
// and stored, jobs/s, the coordinator's CPU (share of a core, and per stored row) and
// memory (from /proc of its pid), the assignment latency, the slots' idle fraction, and the
// bench's own CPU (its processes share the machine's cores with the coordinator).
//
//   build/bench/fleet_bench --slots 1024 --rate 4400 --job-size 1024 --seconds 20
//   build/bench/fleet_bench --slots 256 --coordinator-env BIKEOFC_INSERT_ROWS=1   # the one-row
//   path
//
// Traffic stays on loopback (deploy/cyclonedds-loopback.xml, a private deployment name).

#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <list>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "bikeofc/protocol/child_process.hpp"
#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment.hpp"
#include "bikeofc/protocol/process_identity.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "process_usage.hpp"
#include "simulated_worker.hpp"

namespace {

namespace fs = std::filesystem;
using namespace bikeofc;
using Clock = std::chrono::system_clock;

std::atomic<bool> stop_requested{false};
void on_stop(int) { stop_requested = true; }

struct Options {
  int slots = 1024;
  int processes = 4;
  int workers_per_process = 4;
  double rate = 4400.0;
  int job_size = 1024;
  std::string store = "trials";  // the experiment's "store": trials or summary
  int points = 64;
  double warmup = 8.0;
  double seconds = 15.0;
  std::string coordinator = BIKEOFC_BENCH_COORDINATOR;
  std::vector<std::string> coordinator_args;
  std::vector<std::string> coordinator_env;
  int domain = 0;
  std::string json_path;
  // A slot process (started by the bench itself).
  int slot_process = -1;
  std::string deployment;
  std::int64_t window_start_ms = 0, window_end_ms = 0;
  std::string stats_path;
};

Clock::time_point from_ms(std::int64_t ms) {
  return Clock::time_point(std::chrono::milliseconds(ms));
}
std::int64_t to_ms(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count();
}

// ---- a slot process -------------------------------------------------------------------

int run_slot_process(const Options& options) {
  std::signal(SIGTERM, on_stop);
  std::signal(SIGINT, on_stop);
  protocol::Deployment deployment = protocol::private_run_deployment(options.domain);
  deployment.name = options.deployment;
  const int workers = options.workers_per_process;
  std::vector<bench::SlotStats> stats(static_cast<std::size_t>(workers));
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) {
    // The process's slots, spread over its workers as evenly as they go.
    const int slots = options.slots / workers + (w < options.slots % workers ? 1 : 0);
    threads.emplace_back([&, w, slots] {
      bench::SimulatedWorkerOptions worker;
      worker.deployment = deployment;
      worker.slots = slots;
      worker.trials_per_second = options.rate;
      worker.window_start = from_ms(options.window_start_ms);
      worker.window_end = from_ms(options.window_end_ms);
      try {
        stats[static_cast<std::size_t>(w)] = bench::run_simulated_worker(worker, stop_requested);
      } catch (const std::exception& error) {
        std::cerr << "fleet_bench: simulated worker failed: " << error.what() << "\n";
        stop_requested = true;
      }
    });
  }
  for (auto& thread : threads) thread.join();
  bench::SlotStats total;
  for (const auto& s : stats) total.add(s);
  nlohmann::json out{{"jobs", total.jobs},
                     {"trials", total.trials},
                     {"slot_seconds", total.slot_seconds},
                     {"idle_seconds", total.idle_seconds},
                     {"malformed", total.malformed},
                     {"latencies", total.assignment_latencies}};
  std::ofstream(options.stats_path) << out.dump();
  return 0;
}

// ---- the bench --------------------------------------------------------------------------

std::string self_path() { return fs::read_symlink("/proc/self/exe").string(); }

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const auto index =
      static_cast<std::size_t>(std::min<double>(values.size() - 1, q * values.size()));
  return values[index];
}

std::int64_t stored_rows(const std::string& database, std::int64_t experiment) {
  storage::ResultStore store(database, storage::OpenMode::read_only);
  const auto row = store.experiment(experiment);
  return row ? row->results_done : 0;
}

struct Sample {
  Clock::time_point at;
  double coordinator_cpu = 0;
  double bench_cpu = 0;  // the slot processes and this one
  std::int64_t stored = 0;
};

int run_bench(const Options& options) {
  std::signal(SIGINT, on_stop);
  std::mt19937 random(std::random_device{}());
  const int domain =
      options.domain > 0 ? options.domain : std::uniform_int_distribution<int>(100, 230)(random);
  const protocol::Deployment deployment = protocol::private_run_deployment(domain);
  fs::path dir = fs::temp_directory_path() / ("bikeofc-fleet-bench-" + protocol::random_hex(8));
  fs::create_directories(dir);
  // Removed on every way out, errors included (declared before the children: they go first).
  struct RemoveOnExit {
    fs::path dir;
    ~RemoveOnExit() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } remove_on_exit{dir};
  const std::string database = (dir / "fleet.db").string();
  const std::vector<std::string> environment{"CYCLONEDDS_URI=" + deployment.dds_uri};

  std::list<protocol::ChildProcess> children;  // killed by PID if still running at the end
  std::vector<std::string> coordinator_argv{options.coordinator,
                                            "--db",
                                            database,
                                            "--deployment",
                                            deployment.name,
                                            "--domain",
                                            std::to_string(domain),
                                            "--max-trials",
                                            "1000000000",
                                            "--max-trials-per-submission",
                                            "1000000000"};
  coordinator_argv.insert(coordinator_argv.end(), options.coordinator_args.begin(),
                          options.coordinator_args.end());
  std::vector<std::string> coordinator_environment = environment;
  coordinator_environment.insert(coordinator_environment.end(), options.coordinator_env.begin(),
                                 options.coordinator_env.end());
  protocol::ChildProcess& coordinator = children.emplace_back(
      coordinator_argv, (dir / "coordinator.log").string(), coordinator_environment);

  // Enough trials that the sweep outlasts the window at any rate one coordinator stores.
  const double offered = options.slots * options.rate;
  const double horizon = options.warmup + options.seconds + 10.0;
  // Rows stop well below 2e6 a second; summaries keep up with what is offered.
  const double storable = options.store == "summary" ? offered : std::min(offered, 2.0e6);
  const auto wanted = static_cast<std::int64_t>(std::ceil(storable * horizon));
  constexpr std::int64_t most_per_point = 100'000;  // the spec's limit
  const std::int64_t points =
      std::max<std::int64_t>(options.points, (wanted + most_per_point - 1) / most_per_point);
  const std::int64_t trials_per_point = (wanted + points - 1) / points;
  const nlohmann::json spec{{"name", "fleet-bench"},
                            {"model", "sdp"},
                            {"trials", trials_per_point},
                            {"duration", 60},
                            {"dt", 0.01},
                            {"seed", 1},
                            {"job_size", options.job_size},
                            {"store", options.store},
                            {"parameters", {{"noise", 0.015}, {"damping", "literal"}}},
                            {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, points}}}}}},
                            {"combine", "grid"}};
  std::int64_t experiment = 0;
  {
    protocol::CoordinatorClient client(deployment);
    if (!client.wait_for_coordinator(std::chrono::seconds(30))) {
      std::cerr << "fleet_bench: the coordinator did not answer (log: " << dir / "coordinator.log"
                << ")\n";
      return 1;
    }
    const protocol::Reply reply =
        client.call(protocol::RequestKind::submit, 0, spec.dump(), std::chrono::minutes(2));
    if (reply.status != protocol::ReplyStatus::ok) {
      std::cerr << "fleet_bench: submit refused: " << reply.message << "\n";
      return 1;
    }
    experiment = nlohmann::json::parse(reply.text).at("experiments").at(0).get<std::int64_t>();
  }

  const Clock::time_point window_start =
      Clock::now() + std::chrono::milliseconds(static_cast<std::int64_t>(options.warmup * 1000));
  const Clock::time_point window_end =
      window_start + std::chrono::milliseconds(static_cast<std::int64_t>(options.seconds * 1000));
  std::vector<protocol::ChildProcess*> slot_processes;
  for (int p = 0; p < options.processes; ++p) {
    const int slots =
        options.slots / options.processes + (p < options.slots % options.processes ? 1 : 0);
    const std::vector<std::string> argv{self_path(),
                                        "--slot-process",
                                        std::to_string(p),
                                        "--deployment",
                                        deployment.name,
                                        "--domain",
                                        std::to_string(domain),
                                        "--slots",
                                        std::to_string(slots),
                                        "--workers-per-process",
                                        std::to_string(options.workers_per_process),
                                        "--rate",
                                        std::to_string(options.rate),
                                        "--window-start-ms",
                                        std::to_string(to_ms(window_start)),
                                        "--window-end-ms",
                                        std::to_string(to_ms(window_end)),
                                        "--stats",
                                        (dir / ("slots-" + std::to_string(p) + ".json")).string()};
    slot_processes.push_back(&children.emplace_back(
        argv, (dir / ("slots-" + std::to_string(p) + ".log")).string(), environment, SIGTERM));
  }

  const auto sample = [&] {
    Sample s;
    s.at = Clock::now();
    if (const auto usage = bench::process_usage(coordinator.pid()))
      s.coordinator_cpu = usage->cpu_seconds;
    for (auto* child : slot_processes) {
      if (const auto usage = bench::process_usage(child->pid())) s.bench_cpu += usage->cpu_seconds;
    }
    if (const auto usage = bench::process_usage(getpid())) s.bench_cpu += usage->cpu_seconds;
    s.stored = stored_rows(database, experiment);
    return s;
  };
  std::this_thread::sleep_until(window_start);
  const Sample first = sample();
  std::this_thread::sleep_until(window_end);
  const Sample last = sample();
  const auto memory = bench::process_usage(coordinator.pid());

  for (auto* child : slot_processes) child->send_signal(SIGTERM);
  bench::SlotStats slots;
  for (int p = 0; p < options.processes; ++p) {
    slot_processes[static_cast<std::size_t>(p)]->wait_for(std::chrono::seconds(30));
    std::ifstream in(dir / ("slots-" + std::to_string(p) + ".json"));
    if (!in) continue;
    const auto j = nlohmann::json::parse(in);
    bench::SlotStats s;
    s.jobs = j.at("jobs");
    s.trials = j.at("trials");
    s.slot_seconds = j.at("slot_seconds");
    s.idle_seconds = j.at("idle_seconds");
    s.malformed = j.at("malformed");
    s.assignment_latencies = j.at("latencies").get<std::vector<double>>();
    slots.add(s);
  }
  const auto final_row = [&] {
    storage::ResultStore store(database, storage::OpenMode::read_only);
    return store.experiment(experiment);
  }();
  coordinator.stop(std::chrono::seconds(20));

  const double window = std::chrono::duration<double>(last.at - first.at).count();
  const double stored_per_second = static_cast<double>(last.stored - first.stored) / window;
  const double coordinator_cores = (last.coordinator_cpu - first.coordinator_cpu) / window;
  const double bench_cores = (last.bench_cpu - first.bench_cpu) / window;
  const double per_row_us =
      stored_per_second > 0 ? 1e6 * coordinator_cores / stored_per_second : NAN;
  const double jobs_per_second = static_cast<double>(slots.jobs) / window;
  const double busy = slots.slot_seconds > 0 ? 1.0 - slots.idle_seconds / slots.slot_seconds : NAN;
  const bool finished = final_row && final_row->status == storage::ExperimentStatus::done;
  const nlohmann::json report{
      {"slots", options.slots},
      {"processes", options.processes},
      {"simulated_workers", options.processes * options.workers_per_process},
      {"rate_per_slot", options.rate},
      {"job_size", options.job_size},
      {"store", options.store},
      {"coordinator_args", options.coordinator_args},
      {"coordinator_env", options.coordinator_env},
      {"window_seconds", window},
      {"offered_trials_per_second", offered},
      {"returned_trials_per_second", static_cast<double>(slots.trials) / window},
      {"stored_trials_per_second", stored_per_second},
      {"jobs_per_second", jobs_per_second},
      {"coordinator_cores", coordinator_cores},
      {"coordinator_us_per_stored_row", per_row_us},
      {"coordinator_rss_mib", memory ? memory->resident_mib : NAN},
      {"coordinator_peak_rss_mib", memory ? memory->peak_resident_mib : NAN},
      {"assignment_latency_ms_p50", 1e3 * percentile(slots.assignment_latencies, 0.5)},
      {"assignment_latency_ms_p99", 1e3 * percentile(slots.assignment_latencies, 0.99)},
      {"slots_busy_fraction", busy},
      {"bench_cores", bench_cores},
      {"machine_cores", std::thread::hardware_concurrency()},
      {"malformed", slots.malformed},
      {"experiment_finished_early", finished}};
  std::printf(
      "slots %d (%d processes x %d workers), %.0f trials/s each, job size %d, store %s, window "
      "%.1f s%s\n"
      "  offered   %12.0f trials/s\n  returned  %12.0f trials/s  (%.0f jobs/s)\n"
      "  stored    %12.0f trials/s\n"
      "  coordinator %.2f cores, %.2f us per stored row, RSS %.0f MiB (peak %.0f)\n"
      "  assignment latency p50 %.2f ms, p99 %.2f ms; slots busy %.1f%%\n"
      "  the bench itself: %.2f cores of %u\n",
      options.slots, options.processes, options.workers_per_process, options.rate, options.job_size,
      options.store.c_str(), window,
      options.coordinator_env.empty() ? "" : (", " + options.coordinator_env.front()).c_str(),
      offered, static_cast<double>(slots.trials) / window, jobs_per_second, stored_per_second,
      coordinator_cores, per_row_us, memory ? memory->resident_mib : NAN,
      memory ? memory->peak_resident_mib : NAN, 1e3 * percentile(slots.assignment_latencies, 0.5),
      1e3 * percentile(slots.assignment_latencies, 0.99), 100.0 * busy, bench_cores,
      std::thread::hardware_concurrency());
  if (finished)
    std::printf("  WARNING: the sweep finished inside the window; rates are lower bounds\n");
  std::cout << report.dump() << "\n";
  if (!options.json_path.empty())
    std::ofstream(options.json_path, std::ios::app) << report.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"Loads one bikeofc-coordinator with simulated worker slots on loopback DDS"};
  app.add_option("--slots", options.slots, "Simulated worker slots (cores), in all")
      ->check(CLI::Range(1, 100000));
  app.add_option("--processes", options.processes, "Processes the slots run in")
      ->check(CLI::Range(1, 32));
  app.add_option("--workers-per-process", options.workers_per_process,
                 "Simulated workers (DDS participants) per process")
      ->check(CLI::Range(1, 16));
  app.add_option("--rate", options.rate, "Trials/s of one slot (a core's rate)")
      ->check(CLI::Range(1.0, 1e7));
  app.add_option("--job-size", options.job_size, "Trials per job")->check(CLI::Range(1, 100000));
  app.add_option("--store", options.store,
                 "The experiment's \"store\": per-trial rows or summary blocks")
      ->check(CLI::IsMember({"trials", "summary"}));
  app.add_option("--points", options.points, "Sweep points")->check(CLI::Range(1, 100000));
  app.add_option("--warmup", options.warmup, "Seconds before the window")
      ->check(CLI::Range(2.0, 600.0));
  app.add_option("--seconds", options.seconds, "The measuring window [s]")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--coordinator", options.coordinator, "The bikeofc-coordinator to load");
  app.add_option("--coordinator-arg", options.coordinator_args,
                 "An extra coordinator option (repeatable)")
      ->allow_extra_args(false);
  app.add_option(
         "--coordinator-env", options.coordinator_env,
         "NAME=VALUE in the coordinator's environment (repeatable), e.g. BIKEOFC_INSERT_ROWS=1")
      ->allow_extra_args(false);
  app.add_option("--domain", options.domain, "DDS domain id (default: random in 100..230)")
      ->check(CLI::Range(1, 232));
  app.add_option("--json", options.json_path, "Append the report as a JSON line to this file");
  app.add_option("--slot-process", options.slot_process)->group("");
  app.add_option("--deployment", options.deployment)->group("");
  app.add_option("--window-start-ms", options.window_start_ms)->group("");
  app.add_option("--window-end-ms", options.window_end_ms)->group("");
  app.add_option("--stats", options.stats_path)->group("");
  CLI11_PARSE(app, argc, argv);
  try {
    return options.slot_process >= 0 ? run_slot_process(options) : run_bench(options);
  } catch (const std::exception& error) {
    std::cerr << "fleet_bench: " << error.what() << "\n";
    return 1;
  }
}
