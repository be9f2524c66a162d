// Time of one 60 s closed-loop trial on one core: the hot path of every experiment.
// Run: build/bench/trial_bench  (Google Benchmark; report in the closing note).

#include <benchmark/benchmark.h>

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
BENCHMARK(BM_PreparePoint)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
