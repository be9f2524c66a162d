// The closed-loop trial (MODEL.md section 4): determinism, integrator agreement, the
// learned-noise invariant and [M]'s sanity results.

#include "bikeofc/core/trial.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "lanes/random_stream.hpp"

namespace bikeofc::core {
namespace {

PointSpec sdp_point(double speed_fraction = 1.0, double noise = 0.015) {
  PointSpec spec;
  spec.controller.speed_fraction = speed_fraction;
  spec.controller.noise = NoiseAmplitudes::uniform(noise);
  return spec;
}

bool bit_identical(const TrialResult& a, const TrialResult& b) {
  return a.skid == b.skid && a.fell == b.fell && a.intervals == b.intervals &&
         a.skid_time.has_value() == b.skid_time.has_value() &&
         (!a.skid_time || std::memcmp(&*a.skid_time, &*b.skid_time, sizeof(double)) == 0) &&
         std::memcmp(&a.rms_cog_lean, &b.rms_cog_lean, sizeof(double)) == 0 &&
         std::memcmp(&a.max_curvature, &b.max_curvature, sizeof(double)) == 0 &&
         std::memcmp(&a.max_steer_rate, &b.max_steer_rate, sizeof(double)) == 0 &&
         std::memcmp(&a.rms_steer, &b.rms_steer, sizeof(double)) == 0 &&
         std::memcmp(&a.rms_upper_lean, &b.rms_upper_lean, sizeof(double)) == 0;
}

TEST(Trial, SameKeyGivesBitIdenticalResultsAcrossRunsAndThreads) {
  const PreparedPoint point = prepare_point(sdp_point(0.95, 0.03));
  std::vector<TrialResult> serial(16), threaded(16);
  for (std::uint64_t i = 0; i < 16; ++i) serial[i] = run_trial(point, {7, 3, i});
  // Threads take trials in reverse, interleaved order, with a fresh design of the same point.
  const PreparedPoint again = prepare_point(sdp_point(0.95, 0.03));
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t) {
    pool.emplace_back([&, t] {
      for (int i = 15 - t; i >= 0; i -= 4)
        threaded[i] = run_trial(again, {7, 3, static_cast<std::uint64_t>(i)});
    });
  }
  for (auto& thread : pool) thread.join();
  for (int i = 0; i < 16; ++i) EXPECT_TRUE(bit_identical(serial[i], threaded[i])) << "trial " << i;
  // And the key matters: another trial index or point gives other noise.
  EXPECT_NE(serial[0].rms_cog_lean, serial[1].rms_cog_lean);
  EXPECT_NE(run_trial(point, {7, 4, 0}).rms_cog_lean, serial[0].rms_cog_lean);
  EXPECT_NE(run_trial(point, {8, 3, 0}).rms_cog_lean, serial[0].rms_cog_lean);
}

TEST(Trial, TracedTrialEqualsUntracedTrial) {
  const PreparedPoint point = prepare_point(sdp_point());
  std::vector<TraceSample> trace;
  const TrialResult traced = run_trial_traced(point, {1, 0, 2}, trace);
  EXPECT_TRUE(bit_identical(traced, run_trial(point, {1, 0, 2})));
  ASSERT_EQ(trace.size(), 3001u);
  EXPECT_DOUBLE_EQ(trace.back().time, 60.0);
}

TEST(Trial, IntegratorsAgreeOnOneTrialWithinTheAdaptiveTolerance) {
  PointSpec dopri = sdp_point();
  dopri.trial.duration = 20;
  PointSpec rk4 = dopri;
  rk4.trial.integrator = IntegratorKind::rk4;
  rk4.trial.rk4_substeps = 16;  // effectively exact against a 1e-3 tolerance
  std::vector<TraceSample> a, b;
  run_trial_traced(prepare_point(dopri), {1, 0, 0}, a);
  const TrialResult rb = run_trial_traced(prepare_point(rk4), {1, 0, 0}, b);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    worst = std::max(worst, (a[k].state - b[k].state).cwiseAbs().maxCoeff());
    scale = std::max(scale, b[k].state.cwiseAbs().maxCoeff());
  }
  // Same noise, stable loop: the trajectories differ by no more than the tolerance allows
  // (rtol 1e-3 of the state's magnitude, plus atol).
  EXPECT_LT(worst, 1e-3 * scale + 1e-6) << "scale " << scale;
  EXPECT_GT(scale, 0.01);
  // Tightening Dormand-Prince brings it onto RK4 much more closely.
  dopri.trial.relative_tolerance = 1e-9;
  dopri.trial.absolute_tolerance = 1e-12;
  const TrialResult tight = run_trial(prepare_point(dopri), {1, 0, 0});
  EXPECT_NEAR(tight.rms_cog_lean, rb.rms_cog_lean, 1e-8 * rb.rms_cog_lean);
}

TEST(Trial, DefaultRk4StepMatchesAFineRk4) {
  PointSpec coarse = sdp_point();
  coarse.trial.integrator = IntegratorKind::rk4;
  PointSpec fine = coarse;
  fine.trial.rk4_substeps = 16;
  ASSERT_EQ(coarse.trial.rk4_substeps, 1);
  const PreparedPoint a = prepare_point(coarse), b = prepare_point(fine);
  for (std::uint64_t i = 0; i < 5; ++i) {
    const TrialResult ra = run_trial(a, {1, 0, i}), rb = run_trial(b, {1, 0, i});
    EXPECT_NEAR(ra.rms_cog_lean, rb.rms_cog_lean, 1e-5 * rb.rms_cog_lean);
    EXPECT_NEAR(ra.max_curvature, rb.max_curvature, 1e-5 * rb.max_curvature);
    EXPECT_NEAR(ra.max_steer_rate, rb.max_steer_rate, 1e-5 * rb.max_steer_rate);
  }
}

TEST(Trial, SensorFractionFEqualsMotorFractionOneOverF) {
  for (const double f : {0.1, 0.3162, 3.0, 10.0}) {
    PointSpec sensor = sdp_point(1.0, 0.035), motor = sensor;
    sensor.controller.ofc().sensor_fraction = f;
    motor.controller.ofc().motor_fraction = 1.0 / f;
    const PreparedPoint a = prepare_point(sensor), b = prepare_point(motor);
    for (std::uint64_t i = 0; i < 10; ++i) {
      const TrialResult ra = run_trial(a, {1, 0, i}), rb = run_trial(b, {1, 0, i});
      EXPECT_EQ(ra.skid, rb.skid) << "f " << f << " trial " << i;
      EXPECT_NEAR(ra.rms_cog_lean, rb.rms_cog_lean, 1e-9);
      EXPECT_NEAR(ra.max_curvature, rb.max_curvature, 1e-9);
      EXPECT_NEAR(ra.max_steer_rate, rb.max_steer_rate, 1e-9);
    }
  }
}

TEST(Trial, PaperNoiseModelIsWhiteNoiseOfAmplitudeHSquaredC) {
  // MODEL.md section 6 item 4: "paper" at amplitude c and learned motor fraction f applies
  // the per-interval noise and learns the Psi_h of "white" at h^2 c, and its Sigma_h is that
  // of "white" at h^2 c with fraction f / h^2. So the consistent "paper" filter is f = h^2.
  for (const double f : {4e-4, 1e-2, 0.4}) {
    PointSpec paper = sdp_point(1.0, 0.035);
    const double h = 2 * paper.trial.dt;
    paper.controller.ofc().motor_fraction = f;
    PointSpec white = sdp_point(1.0, h * h * 0.035);
    white.controller.noise_model = NoiseModel::white;
    white.controller.ofc().motor_fraction = f / (h * h);
    const PreparedPoint a = prepare_point(paper), b = prepare_point(white);
    for (std::uint64_t i = 0; i < 10; ++i) {
      const TrialResult ra = run_trial(a, {1, 0, i}), rb = run_trial(b, {1, 0, i});
      EXPECT_EQ(ra.skid, rb.skid) << "f " << f << " trial " << i;
      EXPECT_EQ(ra.intervals, rb.intervals) << "f " << f << " trial " << i;
      EXPECT_NEAR(ra.rms_cog_lean, rb.rms_cog_lean, 1e-7 * rb.rms_cog_lean);
      EXPECT_NEAR(ra.max_curvature, rb.max_curvature, 1e-7 * rb.max_curvature);
    }
  }
}

TEST(Trial, SdpAtTrueSpeedNeverSkidsAtLowNoiseAsPublished) {
  // [M] study 3: c = 0.015 with the true speed gives no skid in 100 trials of 60 s.
  const PreparedPoint point = prepare_point(sdp_point(1.0, 0.015));
  int skids = 0;
  double max_lean = 0.0, max_rate = 0.0;
  for (std::uint64_t i = 0; i < 100; ++i) {
    const TrialResult r = run_trial(point, {1, 0, i});
    skids += r.skid;
    max_lean = std::max(max_lean, r.rms_cog_lean);
    max_rate = std::max(max_rate, r.max_steer_rate);
    EXPECT_EQ(r.intervals, 3000);
  }
  EXPECT_EQ(skids, 0);
  EXPECT_LT(max_lean, 0.2637);      // [M]'s comfortable lean angle
  EXPECT_LT(max_rate, 13.33 / 10);  // an order of magnitude below the hand-speed bound
}

TEST(Trial, SdpWithUnderestimatedSpeedMostlySkidsAsPublished) {
  // [M] study 3: at speed fraction 0.9 the internal model is too wrong to balance.
  const PreparedPoint point = prepare_point(sdp_point(0.9, 0.015));
  int skids = 0;
  for (std::uint64_t i = 0; i < 100; ++i) {
    const TrialResult r = run_trial(point, {1, 0, i});
    skids += r.skid;
    if (r.skid) {
      ASSERT_TRUE(r.skid_time.has_value());
      EXPECT_GT(*r.skid_time, 0.0);
      EXPECT_LT(r.intervals, 3000);
    }
  }
  EXPECT_GT(skids, 50);
}

TEST(Trial, BdpIsBalancedAtItsStudyThreeNoise) {
  PointSpec spec;
  spec.model.kind = ModelKind::bdp;
  spec.controller.noise = NoiseAmplitudes::uniform(0.1944);
  const PreparedPoint point = prepare_point(spec);
  int skids = 0;
  for (std::uint64_t i = 0; i < 20; ++i) skids += run_trial(point, {1, 0, i}).skid;
  EXPECT_EQ(skids, 0);
}

TEST(Trial, InvalidSpecIsRefusedNamingTheField) {
  PointSpec spec;
  spec.controller.speed_fraction = -1;
  try {
    prepare_point(spec);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("speed_fraction = -1: must be in (0, 10]"),
              std::string::npos)
        << error.what();
  }
  spec = PointSpec{};
  spec.controller.ofc().motor_delay = 2.5;  // delays are allowed in [0, 2] s (MODEL.md section 5)
  EXPECT_THROW(prepare_point(spec), std::invalid_argument);
}

TEST(LaneNormalStreams, GivesStandardNormalsThatDependOnTheWholeKey) {
  const auto first_normals = [](const TrialKey& key) {
    LaneNormalStreams<double> stream;
    stream.start_lane(0, key);
    return stream.next_normals<4>({true});
  };
  LaneNormalStreams<double> stream;
  stream.start_lane(0, {1, 2, 3});
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; i += 8) {
    for (const double x : stream.next_normals<4>({true})) {
      sum += x;
      sum2 += x * x;
    }
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  const double first = first_normals({1, 2, 3})[0];
  EXPECT_EQ(first, first_normals({1, 2, 3})[0]);
  EXPECT_NE(first, first_normals({1, 3, 2})[0]);
  EXPECT_NE(first, first_normals({2, 2, 3})[0]);
}

}  // namespace
}  // namespace bikeofc::core
