// Time of one 60 s closed-loop trial on one core: the hot path of every experiment, run one
// by one (run_trial) and side by side in SIMD lanes (run_trials_in_lanes, issue 13), in the
// same run. Compare items_per_second (trials per second); the batched ones' time is per
// batch of trials_per_batch trials.
// Run: build/bench/trial_bench  (Google Benchmark; report in the closing note).

#include <benchmark/benchmark.h>

#include <vector>

#include "bikeofc/core/batched_trials.hpp"
#include "bikeofc/core/trial.hpp"

namespace {

using namespace bikeofc::core;

PreparedPoint prepared(ModelKind kind, IntegratorKind integrator) {
  PointSpec spec;
  spec.model.kind = kind;
  spec.trial.integrator = integrator;
  spec.controller.noise = NoiseAmplitudes::uniform(kind == ModelKind::sdp ? 0.015 : 0.1944);
  return prepare_point(spec);
}

void run_trials(benchmark::State& state, ModelKind kind, IntegratorKind integrator) {
  const PreparedPoint point = prepared(kind, integrator);
  std::uint64_t trial = 0;
  std::int64_t skids = 0;
  for (auto _ : state) {
    const TrialResult result = run_trial(point, {1, 0, trial++});
    benchmark::DoNotOptimize(result);
    skids += result.skid;
  }
  state.SetItemsProcessed(state.iterations());
  // A skidded trial stops early and would flatter the timing: report how many there were.
  state.counters["skid_fraction"] =
      static_cast<double>(skids) / static_cast<double>(state.iterations());
}

constexpr int trials_per_batch = 32;

// state.range(0): the lane width (its instruction set is the label: doubles, sse2, avx2, avx512).
void run_batched_trials(benchmark::State& state, ModelKind kind, IntegratorKind integrator) {
  const PreparedPoint point = prepared(kind, integrator);
  const int width = static_cast<int>(state.range(0));
  state.SetLabel(lane_isa_name(width));
  std::vector<TrialKey> keys(trials_per_batch);
  std::vector<TrialResult> results(trials_per_batch);
  std::uint64_t trial = 0;
  std::int64_t skids = 0;
  for (auto _ : state) {
    for (TrialKey& key : keys) key = {1, 0, trial++};
    run_trials_in_lanes(point, keys, results, width);
    benchmark::DoNotOptimize(results.data());
    for (const TrialResult& result : results) skids += result.skid;
  }
  const auto trials = static_cast<std::int64_t>(trial);
  state.SetItemsProcessed(trials);
  state.counters["skid_fraction"] = static_cast<double>(skids) / static_cast<double>(trials);
}

void lane_widths(benchmark::internal::Benchmark* b) {
  for (const int width : batched_lane_widths()) b->Arg(width);
}

void BM_SdpTrialRk4Batched(benchmark::State& state) {
  run_batched_trials(state, ModelKind::sdp, IntegratorKind::rk4);
}
void BM_SdpTrialDormandPrinceBatched(benchmark::State& state) {
  run_batched_trials(state, ModelKind::sdp, IntegratorKind::dopri5);
}
void BM_BdpTrialRk4Batched(benchmark::State& state) {
  run_batched_trials(state, ModelKind::bdp, IntegratorKind::rk4);
}
void BM_BdpTrialDormandPrinceBatched(benchmark::State& state) {
  run_batched_trials(state, ModelKind::bdp, IntegratorKind::dopri5);
}

void BM_SdpTrialRk4(benchmark::State& state) {
  run_trials(state, ModelKind::sdp, IntegratorKind::rk4);
}
void BM_SdpTrialDormandPrince(benchmark::State& state) {
  run_trials(state, ModelKind::sdp, IntegratorKind::dopri5);
}
void BM_BdpTrialRk4(benchmark::State& state) {
  run_trials(state, ModelKind::bdp, IntegratorKind::rk4);
}
void BM_BdpTrialDormandPrince(benchmark::State& state) {
  run_trials(state, ModelKind::bdp, IntegratorKind::dopri5);
}

void BM_PreparePoint(benchmark::State& state) {
  PointSpec spec;
  for (auto _ : state) benchmark::DoNotOptimize(prepare_point(spec));
}

BENCHMARK(BM_SdpTrialRk4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SdpTrialDormandPrince)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BdpTrialRk4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BdpTrialDormandPrince)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SdpTrialRk4Batched)->Apply(lane_widths)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SdpTrialDormandPrinceBatched)->Apply(lane_widths)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BdpTrialRk4Batched)->Apply(lane_widths)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BdpTrialDormandPrinceBatched)->Apply(lane_widths)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PreparePoint)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
