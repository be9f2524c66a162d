// Time and peak memory of ResultStore::create_experiment for a 1e6-point experiment (the
// largest spec::SpecLimits allows), and the longest hold of the write lock, measured as the
// longest wait of another connection that stores one trial row whenever it can meanwhile.
// Not a test: a number to report.
//
//   build/bench/create_experiment_bench [POINTS [alone]]   (default 1000000; "alone": without
//                                                           the other connection)
//
// Peak RSS (getrusage) includes the spec's own expansion of its points, which is not the
// store's.

#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include "bikeofc/storage/result_store.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double peak_rss_megabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t points = argc > 1 ? std::stoll(argv[1]) : 1'000'000;
  const bool alone = argc > 2 && std::string(argv[2]) == "alone";
  std::random_device random;
  const fs::path directory =
      fs::temp_directory_path() / ("bikeofc-create-bench-" + std::to_string(random()));
  fs::create_directories(directory);
  const std::string path = (directory / "bench.db").string();

  const double rss_before = peak_rss_megabytes();
  const auto parse_start = Clock::now();
  const auto experiment = bikeofc::spec::parse_experiment(
      nlohmann::json{{"name", "big"},
                     {"model", "sdp"},
                     {"trials", 10},
                     {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, points}}}}}}});
  const auto parse_end = Clock::now();
  const double rss_after_parse = peak_rss_megabytes();

  bikeofc::storage::ResultStore store(path);
  const auto other_id =
      store.create_experiment(bikeofc::spec::parse_experiment(nlohmann::json{
                                  {"name", "running"}, {"model", "sdp"}, {"trials", 100000}}),
                              "bench");

  // Another connection, as the coordinator's trial ingest: one row per transaction, timing
  // each (the busy timeout waits while the lock is held).
  std::atomic<bool> stop = false;
  double longest_wait = 0.0;
  std::int64_t rows = 0;
  std::thread ingest([&] {
    if (alone) return;
    bikeofc::storage::ResultStore other(path);
    while (!stop) {
      bikeofc::storage::StoredTrial trial;
      trial.experiment_id = other_id;
      trial.trial = rows;
      trial.worker = "bench";
      const auto start = Clock::now();
      other.insert_trials(std::span(&trial, 1));
      longest_wait = std::max(longest_wait, seconds_between(start, Clock::now()));
      ++rows;
    }
  });

  const auto create_start = Clock::now();
  store.create_experiment(experiment, "bench");
  const auto create_end = Clock::now();
  stop = true;
  ingest.join();
  const double rss_end = peak_rss_megabytes();

  std::printf("points: %lld\n", static_cast<long long>(points));
  std::printf("parse_experiment: %.2f s, peak RSS %.0f MB (from %.0f MB)\n",
              seconds_between(parse_start, parse_end), rss_after_parse, rss_before);
  std::printf("create_experiment: %.2f s, peak RSS %.0f MB\n",
              seconds_between(create_start, create_end), rss_end);
  std::printf("database: %.0f MB\n", static_cast<double>(fs::file_size(path)) / 1e6);
  std::printf("other connection meanwhile: %lld single-row transactions, longest %.3f s\n",
              static_cast<long long>(rows), longest_wait);
  std::error_code ignored;
  fs::remove_all(directory, ignored);
  return 0;
}
