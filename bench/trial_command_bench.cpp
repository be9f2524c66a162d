// `bikeofc trial --trials 2000` on one core: the 2,000 trials of the command's default point
// (no point option given) through the command's own path (cli::run_point_trials on one thread),
// against run_trial one key at a time (the path the command took before it was batched) and
// against the worker's per-core path (core::run_trials in batches of the worker's 32 trials),
// in the same run. Compare items_per_second (trials per second); each iteration is the 2,000.
// Run: build/bench/trial_command_bench --benchmark_repetitions=5
//        --benchmark_enable_random_interleaving=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "bikeofc/core/batched_trials.hpp"
#include "bikeofc/core/trial.hpp"
#include "point_options.hpp"
#include "point_trials.hpp"

namespace {

using namespace bikeofc;

constexpr std::int64_t kTrials = 2000;
constexpr std::uint64_t kSeed = 1;         // the command's defaults: --seed 1 --point 0
constexpr std::int64_t kWorkerBatch = 32;  // worker_service.cpp's trials_per_batch

const core::PreparedPoint& default_point() {
  static const core::PreparedPoint point = core::prepare_point(cli::resolve_point({}));
  return point;
}

std::vector<core::TrialKey> keys() {
  std::vector<core::TrialKey> out;
  for (std::int64_t i = 0; i < kTrials; ++i)
    out.push_back({kSeed, 0, static_cast<std::uint64_t>(i)});
  return out;
}

void finish(benchmark::State& state, std::int64_t skids) {
  state.SetItemsProcessed(state.iterations() * kTrials);
  state.counters["skids"] = static_cast<double>(skids);
  state.SetLabel(core::lane_isa_name(core::trial_lane_width()));
}

void BM_TrialCommandOneByOne(benchmark::State& state) {
  const auto& point = default_point();
  const std::vector<core::TrialKey> all = keys();
  std::int64_t skids = 0;
  for (auto _ : state) {
    skids = 0;
    for (const core::TrialKey& key : all) skids += core::run_trial(point, key).skid ? 1 : 0;
    benchmark::DoNotOptimize(skids);
  }
  finish(state, skids);
}

void BM_TrialCommand(benchmark::State& state) {
  const auto& point = default_point();
  std::int64_t skids = 0;
  for (auto _ : state) {
    const std::vector<core::TrialResult> results =
        cli::run_point_trials(point, kSeed, 0, kTrials, /*threads=*/1);
    skids = std::count_if(results.begin(), results.end(), [](const auto& r) { return r.skid; });
    benchmark::DoNotOptimize(skids);
  }
  finish(state, skids);
}

void BM_WorkerPerCore(benchmark::State& state) {
  const auto& point = default_point();
  const std::vector<core::TrialKey> all = keys();
  std::vector<core::TrialResult> results(all.size());
  std::int64_t skids = 0;
  for (auto _ : state) {
    for (std::int64_t first = 0; first < kTrials; first += kWorkerBatch) {
      const auto size = static_cast<std::size_t>(std::min(kWorkerBatch, kTrials - first));
      core::run_trials(point, std::span(all).subspan(static_cast<std::size_t>(first), size),
                       std::span(results).subspan(static_cast<std::size_t>(first), size));
    }
    skids = std::count_if(results.begin(), results.end(), [](const auto& r) { return r.skid; });
    benchmark::DoNotOptimize(skids);
  }
  finish(state, skids);
}

}  // namespace

BENCHMARK(BM_TrialCommandOneByOne)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_TrialCommand)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_WorkerPerCore)->Unit(benchmark::kMillisecond)->MinTime(1.0);

BENCHMARK_MAIN();
