// Cost of the linear stability analyses (MODEL.md section 5) that a "kind": "stability"
// experiment runs once per point, and of one PD rider trial.
// Run: build/bench/stability_bench

#include <benchmark/benchmark.h>

#include "bikeofc/core/pd_rider_linearisation.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial.hpp"

namespace {

using namespace bikeofc::core;

// A point of schemas/examples/delays/pd-rider-map-10000.json: rider A at tau3 = 300 ms,
// tau4 = 260 ms, v = 2 m/s, dt = 0.005 (h = 0.01 s).
PointSpec rider_map_point() {
  PointSpec spec;
  spec.model.speed = 2.0;
  spec.trial.dt = 0.005;
  spec.controller.set_kind(ControllerKind::pd_delay);
  PdRider& rider = spec.controller.pd_rider().rider;
  rider = wang_yi_liu_subject(RiderSubject::A);
  rider.delays.tau3 = 0.3;
  rider.delays.tau4 = 0.26;
  rider.gains.kb2 = 4.5;
  return spec;
}

void BM_PdRiderPointStability(benchmark::State& state) {
  const PointSpec spec = rider_map_point();
  for (auto _ : state) benchmark::DoNotOptimize(point_stability(spec));
}

void BM_PdRiderSampledLoopOnly(benchmark::State& state) {
  const PointSpec spec = rider_map_point();
  for (auto _ : state) benchmark::DoNotOptimize(discrete_stability(spec));
}

void BM_PdRiderContinuousLoopOnly(benchmark::State& state) {
  const PointSpec spec = rider_map_point();
  for (auto _ : state) benchmark::DoNotOptimize(pd_rider_continuous_stability(spec));
}

// Naive OFC at 0.08 s motor delay on the SDP: the LQG design plus the augmented loop.
void BM_OfcPointStability(benchmark::State& state) {
  PointSpec spec;
  spec.controller.ofc().motor_delay = 0.08;
  for (auto _ : state) benchmark::DoNotOptimize(point_stability(spec));
}

// One 60 s trial of rider D with kb2 = 4.5 (stable: the trial runs its full 6000 intervals).
void BM_PdRiderTrialRk4(benchmark::State& state) {
  PointSpec spec = rider_map_point();
  spec.controller.pd_rider().rider = wang_yi_liu_subject(RiderSubject::D);
  spec.controller.pd_rider().rider.gains.kb2 = 4.5;
  spec.trial.integrator = IntegratorKind::rk4;
  const PreparedPoint point = prepare_point(spec);
  std::uint64_t trial = 0;
  std::int64_t skids = 0;
  for (auto _ : state) {
    const TrialResult result = run_trial(point, {1, 0, trial++});
    benchmark::DoNotOptimize(result);
    skids += result.skid;
  }
  state.counters["skid_fraction"] =
      static_cast<double>(skids) / static_cast<double>(state.iterations());
}

BENCHMARK(BM_PdRiderPointStability)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PdRiderSampledLoopOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PdRiderContinuousLoopOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OfcPointStability)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PdRiderTrialRk4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
