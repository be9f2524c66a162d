// Time of one 60 s closed-loop trial on one core: the hot path of every experiment, run one
// by one (run_trial) and side by side in SIMD lanes (run_trials_in_lanes, issue 13), in the
// same run. Compare items_per_second (trials per second); the batched ones' time is per
// batch of trials_per_batch trials.
// Run: build/bench/trial_bench  (Google Benchmark; report in the closing note).

#include <benchmark/benchmark.h>

#include <vector>

#include "bikeofc/core/batched_trials.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/core/trial.hpp"

namespace {

using namespace bikeofc::core;

// The closed loops the batched trial runs: [M]'s OFC on the SDP and the BDP at their noise
// of [M]'s Fig 4, and [W]'s PD rider on the SDP (and on their bikebot) at 2 m/s: subject A with kb2
// = 4.5 m^2/s, as delays/pd-rider-trials.json (its trials skid within the 60 s too, later than with
// the published kb2; scalar and batched runs time the same trials).
enum class Loop { sdp, bdp, pd_rider, pd_rider_bikebot };

PreparedPoint prepared(Loop loop, IntegratorKind integrator) {
  PointSpec spec;
  spec.trial.integrator = integrator;
  switch (loop) {
    case Loop::sdp:
      spec.controller.noise = NoiseAmplitudes::uniform(0.015);
      break;
    case Loop::bdp:
      spec.model.kind = ModelKind::bdp;
      spec.controller.noise = NoiseAmplitudes::uniform(0.1944);
      break;
    case Loop::pd_rider:
    case Loop::pd_rider_bikebot:
      if (loop == Loop::pd_rider_bikebot) spec.model.kind = ModelKind::bikebot;
      spec.model.speed = 2.0;
      spec.controller.set_kind(ControllerKind::pd_delay);
      spec.controller.pd_rider().rider = wang_yi_liu_subject(RiderSubject::A);
      spec.controller.pd_rider().rider.gains.kb2 = 4.5;
      break;
  }
  return prepare_point(spec);
}

void run_trials(benchmark::State& state, Loop loop, IntegratorKind integrator) {
  const PreparedPoint point = prepared(loop, integrator);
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
void run_batched_trials(benchmark::State& state, Loop loop, IntegratorKind integrator) {
  const PreparedPoint point = prepared(loop, integrator);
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
  run_batched_trials(state, Loop::sdp, IntegratorKind::rk4);
}
void BM_SdpTrialDormandPrinceBatched(benchmark::State& state) {
  run_batched_trials(state, Loop::sdp, IntegratorKind::dopri5);
}
void BM_BdpTrialRk4Batched(benchmark::State& state) {
  run_batched_trials(state, Loop::bdp, IntegratorKind::rk4);
}
void BM_BdpTrialDormandPrinceBatched(benchmark::State& state) {
  run_batched_trials(state, Loop::bdp, IntegratorKind::dopri5);
}

void BM_PdRiderTrialRk4Batched(benchmark::State& state) {
  run_batched_trials(state, Loop::pd_rider, IntegratorKind::rk4);
}
void BM_PdRiderTrialDormandPrinceBatched(benchmark::State& state) {
  run_batched_trials(state, Loop::pd_rider, IntegratorKind::dopri5);
}

void BM_BikebotRiderTrialDormandPrinceBatched(benchmark::State& state) {
  run_batched_trials(state, Loop::pd_rider_bikebot, IntegratorKind::dopri5);
}

void BM_SdpTrialRk4(benchmark::State& state) { run_trials(state, Loop::sdp, IntegratorKind::rk4); }
void BM_SdpTrialDormandPrince(benchmark::State& state) {
  run_trials(state, Loop::sdp, IntegratorKind::dopri5);
}
void BM_BdpTrialRk4(benchmark::State& state) { run_trials(state, Loop::bdp, IntegratorKind::rk4); }
void BM_BdpTrialDormandPrince(benchmark::State& state) {
  run_trials(state, Loop::bdp, IntegratorKind::dopri5);
}

void BM_PdRiderTrialRk4(benchmark::State& state) {
  run_trials(state, Loop::pd_rider, IntegratorKind::rk4);
}
void BM_PdRiderTrialDormandPrince(benchmark::State& state) {
  run_trials(state, Loop::pd_rider, IntegratorKind::dopri5);
}

void BM_BikebotRiderTrialDormandPrince(benchmark::State& state) {
  run_trials(state, Loop::pd_rider_bikebot, IntegratorKind::dopri5);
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
BENCHMARK(BM_PdRiderTrialRk4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PdRiderTrialDormandPrince)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PdRiderTrialRk4Batched)->Apply(lane_widths)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PdRiderTrialDormandPrinceBatched)->Apply(lane_widths)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BikebotRiderTrialDormandPrince)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BikebotRiderTrialDormandPrinceBatched)
    ->Apply(lane_widths)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PreparePoint)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
