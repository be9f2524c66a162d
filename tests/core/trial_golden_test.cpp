// Golden values of the undelayed closed-loop trial (MODEL.md section 4), recorded with %a
// (hex-float, exact) from the build before delays were added (commit 532d5b2), re-recorded
// when the trial's sin, cos, tan, log and pow became the product's own (lane_math.hpp; the
// values moved in the last 11 or so bits, relative changes below 1e-10, no outcome changed), and
// when its atan2 did (the CoG lean: 3 of the 15 rms_cog_lean values moved by 1 or 2 ulp). Any
// change to trial.cpp that alters the undelayed loop by one bit fails here; in particular, zero
// motor and sensory delay must reproduce these trials exactly, for both delay-compensation
// variants. The values also pin the numbers behind the [M] reproduction.
//
// Exact equality of doubles is deliberate: the build uses -ffp-contract=off and no
// -ffast-math, so the same build on the same CPU family gives the same bits (README). A
// failure after a compiler or Eigen upgrade with no change to the trial means the values
// must be re-recorded, not that the tolerance must be loosened.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "bikeofc/core/trial.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::same_bits;

enum Case { sdp_dopri5 = 0, sdp_rk4 = 1, bdp_dopri5 = 2, sdp_skidding = 3, bdp_rk4 = 4 };

PointSpec golden_point(int which) {
  PointSpec spec;
  switch (which) {
    case sdp_dopri5:
      break;  // all defaults: SDP, c = 0.015, dopri5, 60 s
    case sdp_rk4:
      spec.trial.integrator = IntegratorKind::rk4;
      break;
    case bdp_dopri5:
      spec.model.kind = ModelKind::bdp;
      spec.controller.noise = NoiseAmplitudes::uniform(0.1944);
      break;
    case sdp_skidding:
      spec.controller.speed_fraction = 0.9;
      break;  // [M] study 3: skids
    case bdp_rk4:
      spec.model.kind = ModelKind::bdp;
      spec.controller.noise = NoiseAmplitudes::uniform(0.1944);
      spec.trial.integrator = IntegratorKind::rk4;
      break;
  }
  return spec;
}

// A TrialResult as the table records it: skid_time -1 for none (the encoding of the day it
// was recorded; the result now has no skid_time then).
struct GoldenResult {
  bool skid, fell;
  double skid_time, rms_cog_lean, max_curvature, max_steer_rate, rms_steer, rms_upper_lean;
  std::int32_t intervals;
};

struct GoldenTrial {
  int point;
  TrialKey key;
  GoldenResult expected;
};

// {point, key, {skid, fell, skid_time, rms_cog_lean, max_curvature, max_steer_rate,
//  rms_steer, rms_upper_lean, intervals}}
const GoldenTrial golden_trials[] = {
    {0,
     {11, 2, 0},
     {false, false, -0x1p+0, 0x1.a7fead80df53cp-5, 0x1.bb957174c9782p-4, 0x1.58fd1cc3417c5p-2,
      0x1.6a6182abd566bp-5, 0x1.5a7af05cd24bp-5, 3000}},
    {0,
     {11, 2, 1},
     {false, false, -0x1p+0, 0x1.6bb1e56151868p-5, 0x1.284506341930ap-3, 0x1.658802140dc18p-2,
      0x1.2418a951603f7p-5, 0x1.3d373005592ecp-5, 3000}},
    {0,
     {11, 2, 2},
     {false, false, -0x1p+0, 0x1.a02fe9e61423cp-5, 0x1.c48a86cf0ffdcp-4, 0x1.795f90b4a9d4ap-2,
      0x1.4d6d83b8abc1cp-5, 0x1.70b2017cd7715p-5, 3000}},
    {1,
     {11, 2, 0},
     {false, false, -0x1p+0, 0x1.a7feaa0d590dbp-5, 0x1.bb9578d5f0e12p-4, 0x1.58fd128cb9773p-2,
      0x1.6a6175266238dp-5, 0x1.5a7af846ad1fbp-5, 3000}},
    {1,
     {11, 2, 1},
     {false, false, -0x1p+0, 0x1.6bb1eeaa03469p-5, 0x1.2844ff56e1abp-3, 0x1.6587de75a36dp-2,
      0x1.2418a7180fc2bp-5, 0x1.3d373edbde4cdp-5, 3000}},
    {1,
     {11, 2, 2},
     {false, false, -0x1p+0, 0x1.a02ff230f0ee7p-5, 0x1.c48a6e39e8793p-4, 0x1.795f8a30bfdf2p-2,
      0x1.4d6d7f36ece2p-5, 0x1.70b210f6a8f9cp-5, 3000}},
    {2,
     {11, 2, 0},
     {false, false, -0x1p+0, 0x1.389cf998d94bep-5, 0x1.bf670dad849b8p-3, 0x1.72e1f9ebb60f8p-1,
      0x1.71db36e7e2c89p-4, 0x1.ef817b3783e0ap-5, 3000}},
    {2,
     {11, 2, 1},
     {false, false, -0x1p+0, 0x1.30292c73b042dp-5, 0x1.efc1dacd6c53dp-3, 0x1.73e61a0be9a13p-1,
      0x1.5d040912f5515p-4, 0x1.c5c51829ad299p-5, 3000}},
    {2,
     {11, 2, 2},
     {false, false, -0x1p+0, 0x1.16dbdc63ab8fbp-5, 0x1.06f357a57c57cp-2, 0x1.8fe3befa11012p-1,
      0x1.52b2950005af1p-4, 0x1.bb071e3028f37p-5, 3000}},
    {3,
     {11, 2, 0},
     {true, false, 0x1.e8a3d70a3d70ap+4, 0x1.e2a2e7d340638p-5, 0x1.99fb3d7f48c6cp-2,
      0x1.10f1dd6d3ac8dp+1, 0x1.d04b6f7d8ce71p-4, 0x1.4052d2763f7c3p-5, 1527}},
    {3,
     {11, 2, 1},
     {true, false, 0x1.3b851eb851eb8p+4, 0x1.fe58236f77461p-5, 0x1.9b31416f608fbp-2,
      0x1.0bad92f23ed78p+1, 0x1.135d24914b7efp-3, 0x1.154bf3b035114p-5, 986}},
    {3,
     {11, 2, 2},
     {true, false, 0x1.c3d70a3d70a3ep+4, 0x1.08d2450724101p-4, 0x1.a6815891cc4bap-2,
      0x1.1289ba0ec0b62p+1, 0x1.055cc79bbaeb9p-3, 0x1.5a89722f5148ap-5, 1412}},
    {4,
     {11, 2, 0},
     {false, false, -0x1p+0, 0x1.389d0e8a7c41cp-5, 0x1.bf671db60d789p-3, 0x1.72e0faf545c3ap-1,
      0x1.71db4a8c24f03p-4, 0x1.ef8178e38fe54p-5, 3000}},
    {4,
     {11, 2, 1},
     {false, false, -0x1p+0, 0x1.3029396fa89b3p-5, 0x1.efc1e2f530b05p-3, 0x1.73e5559eab58dp-1,
      0x1.5d04149e9d57fp-4, 0x1.c5c50c39374cp-5, 3000}},
    {4,
     {11, 2, 2},
     {false, false, -0x1p+0, 0x1.16dbeffbb027ap-5, 0x1.06f35dffe53d9p-2, 0x1.8fe3222c03f99p-1,
      0x1.52b2a690ebbdep-4, 0x1.bb071a4cbccbbp-5, 3000}},
};

::testing::AssertionResult bit_identical(const TrialResult& actual, const GoldenResult& expected) {
  if (actual.skid_time.has_value() != actual.skid) {
    return ::testing::AssertionFailure()
           << "skid_time present: " << actual.skid_time.has_value() << ", skid " << actual.skid;
  }
  const std::pair<const char*, std::pair<double, double>> fields[] = {
      {"skid_time", {actual.skid_time.value_or(-1.0), expected.skid_time}},
      {"rms_cog_lean", {actual.rms_cog_lean, expected.rms_cog_lean}},
      {"max_curvature", {actual.max_curvature, expected.max_curvature}},
      {"max_steer_rate", {actual.max_steer_rate, expected.max_steer_rate}},
      {"rms_steer", {actual.rms_steer, expected.rms_steer}},
      {"rms_upper_lean", {actual.rms_upper_lean, expected.rms_upper_lean}},
  };
  if (actual.skid != expected.skid || actual.fell != expected.fell ||
      actual.intervals != expected.intervals) {
    return ::testing::AssertionFailure()
           << "skid/fell/intervals " << actual.skid << "/" << actual.fell << "/" << actual.intervals
           << " vs " << expected.skid << "/" << expected.fell << "/" << expected.intervals;
  }
  for (const auto& [name, values] : fields) {
    if (!same_bits(values.first, values.second)) {
      char buffer[128];
      std::snprintf(buffer, sizeof buffer, "%s: %a, golden %a", name, values.first, values.second);
      return ::testing::AssertionFailure() << buffer;
    }
  }
  return ::testing::AssertionSuccess();
}

class TrialGolden : public ::testing::TestWithParam<DelayCompensation> {};

TEST_P(TrialGolden, ZeroDelayReproducesTheUndelayedTrialBitForBit) {
  for (int which = sdp_dopri5; which <= bdp_rk4; ++which) {
    PointSpec spec = golden_point(which);
    spec.controller.ofc().delay_compensation = GetParam();
    const PreparedPoint point = prepare_point(spec);
    for (const GoldenTrial& golden : golden_trials) {
      if (golden.point != which) continue;
      EXPECT_TRUE(bit_identical(run_trial(point, golden.key), golden.expected))
          << "point " << which << ", trial " << golden.key.trial;
    }
  }
}

TEST_P(TrialGolden, TracedZeroDelayTrialIsAlsoBitIdentical) {
  PointSpec spec = golden_point(sdp_skidding);
  spec.controller.ofc().delay_compensation = GetParam();
  std::vector<TraceSample> trace;
  const GoldenTrial& golden = golden_trials[9];
  ASSERT_EQ(golden.point, sdp_skidding);
  EXPECT_TRUE(
      bit_identical(run_trial_traced(prepare_point(spec), golden.key, trace), golden.expected));
  EXPECT_TRUE(golden.expected.skid);
}

INSTANTIATE_TEST_SUITE_P(EveryCompensation, TrialGolden,
                         ::testing::Values(DelayCompensation::naive, DelayCompensation::predictive,
                                           DelayCompensation::predictive_printed,
                                           DelayCompensation::predictive_from_measurement),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace bikeofc::core
