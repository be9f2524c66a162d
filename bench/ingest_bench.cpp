// Coordinator ingest rate into SQLite: trial rows per second stored by
// ResultStore::insert_trials, one transaction per batch, into a file database in /tmp (WAL,
// synchronous = NORMAL, as the coordinator runs it). Target (issue 3): >= 50,000 rows/s.
// The third argument is the rows per INSERT statement (BIKEOFC_INSERT_ROWS): 1 is the
// one-row path of old, 64 the default (issue 31), so that one run gives their ratio.
//
//   build/bench/ingest_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"

namespace {

namespace fs = std::filesystem;
using bikeofc::storage::ResultStore;
using bikeofc::storage::StoredTrial;

constexpr int kPoints = 100;
constexpr int kTrialsPerPoint = 100'000;  // room for every row the benchmark may write
constexpr int kJobSize = 50;

fs::path fresh_database() {
  std::random_device random;
  const fs::path directory =
      fs::temp_directory_path() / ("bikeofc-ingest-bench-" + std::to_string(random()));
  fs::create_directories(directory);
  return directory / "ingest.db";
}

StoredTrial make_trial(std::int64_t experiment, std::int64_t point, std::int64_t trial) {
  StoredTrial t;
  t.experiment_id = experiment;
  t.point = point;
  t.trial = trial;
  t.seed = 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(trial + 1);
  t.result.skid = trial % 7 == 0;
  if (t.result.skid) t.result.skid_time = 31.5;
  t.result.rms_cog_lean = 0.0123 + 1e-6 * static_cast<double>(trial % 1000);
  t.result.max_curvature = 0.21 + 1e-5 * static_cast<double>(trial % 997);
  t.result.max_steer_rate = 2.5;
  t.result.rms_steer = 0.01;
  t.result.rms_upper_lean = 0.02;
  t.result.intervals = 3000;
  t.worker = "host-1/12345";
  t.run_seconds = 0.061;
  t.core_version = "0.1.0";
  t.build_flags = "GNU-12.2.0 Release -O3 -DNDEBUG -ffp-contract=off";
  return t;
}

void BM_InsertTrials(benchmark::State& state) {
  const auto batch_size = static_cast<std::int64_t>(state.range(0));
  const bool interleaved = state.range(1) != 0;
  ::setenv("BIKEOFC_INSERT_ROWS", std::to_string(state.range(2)).c_str(), 1);
  const fs::path path = fresh_database();
  std::int64_t rows = 0;
  {
    ResultStore store(path.string());
    const auto spec = bikeofc::spec::parse_experiment(
        {{"name", "ingest"},
         {"model", "sdp"},
         {"trials", kTrialsPerPoint},
         {"sweep", {{"speed_fraction", {{"linspace", {0.5, 1.5, kPoints}}}}}}});
    const std::int64_t experiment = store.create_experiment(spec, "0.1.0");
    std::vector<StoredTrial> batch(static_cast<std::size_t>(batch_size));
    std::int64_t next = 0;  // rows are new each time, as results of distinct trials are
    for (auto _ : state) {
      state.PauseTiming();
      for (auto& trial : batch) {
        if (interleaved) {
          // Worst case: consecutive rows of different points.
          trial = make_trial(experiment, next % kPoints, next / kPoints);
        } else {
          // As jobs deliver them: runs of kJobSize trials of one point, points in turn.
          const std::int64_t job = next / kJobSize;
          trial =
              make_trial(experiment, job % kPoints, (job / kPoints) * kJobSize + next % kJobSize);
        }
        ++next;
      }
      state.ResumeTiming();
      rows += store.insert_trials(batch);
    }
  }
  state.counters["rows_per_second"] =
      benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsRate);
  state.SetItemsProcessed(rows);
  std::error_code ignored;
  fs::remove_all(path.parent_path(), ignored);
}
// Args: rows per batch (one transaction each), interleaved points (1) or job order (0), rows
// per INSERT statement.
BENCHMARK(BM_InsertTrials)
    ->ArgNames({"batch", "interleaved", "insert_rows"})
    ->ArgsProduct({{100, 1000, 10000}, {0, 1}, {1, 64}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A batch that arrives twice: the duplicate is ignored on the primary key.
void BM_InsertDuplicateTrials(benchmark::State& state) {
  const auto batch_size = static_cast<std::int64_t>(state.range(0));
  const fs::path path = fresh_database();
  {
    ResultStore store(path.string());
    const auto spec = bikeofc::spec::parse_experiment(
        {{"name", "ingest"}, {"model", "sdp"}, {"trials", batch_size}});
    const std::int64_t experiment = store.create_experiment(spec, "0.1.0");
    std::vector<StoredTrial> batch;
    for (std::int64_t i = 0; i < batch_size; ++i) batch.push_back(make_trial(experiment, 0, i));
    store.insert_trials(batch);
    for (auto _ : state) benchmark::DoNotOptimize(store.insert_trials(batch));
  }
  state.counters["rows_per_second"] = benchmark::Counter(
      static_cast<double>(state.iterations() * batch_size), benchmark::Counter::kIsRate);
  std::error_code ignored;
  fs::remove_all(path.parent_path(), ignored);
}
BENCHMARK(BM_InsertDuplicateTrials)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
