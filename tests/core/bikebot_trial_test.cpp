// [W]'s delayed PD rider on [W]'s rider-bikebot in trials (MODEL.md section 7), and what the
// bikebot refuses.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "bikeofc/core/trial.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::bits;

PointSpec bikebot_trial_point(RiderSubject subject = RiderSubject::A) {
  PointSpec spec;
  spec.model.kind = ModelKind::bikebot;
  spec.model.speed = 2.0;  // [W]'s riding speed, 1.7-2.3 m/s
  spec.controller.set_kind(ControllerKind::pd_delay);
  spec.controller.pd_rider().rider = wang_yi_liu_subject(subject);
  spec.controller.noise = NoiseAmplitudes::uniform(0.01);
  spec.trial.duration = 5.0;
  return spec;
}

TEST(BikebotTrial, PdRiderTrialRunsAndIsDeterministic) {
  const PreparedPoint point = prepare_point(bikebot_trial_point());
  std::vector<TraceSample> trace;
  const TrialResult first = run_trial_traced(point, {11, 2, 5}, trace);
  const TrialResult again = run_trial(prepare_point(bikebot_trial_point()), {11, 2, 5});
  EXPECT_GT(first.intervals, 10);
  EXPECT_TRUE(std::isfinite(first.rms_cog_lean));
  EXPECT_GT(first.rms_steer, 0.0);
  EXPECT_EQ(first.intervals, again.intervals);
  EXPECT_EQ(first.skid, again.skid);
  EXPECT_EQ(bits(first.rms_cog_lean), bits(again.rms_cog_lean));
  EXPECT_EQ(bits(first.rms_steer), bits(again.rms_steer));
  EXPECT_EQ(bits(first.max_steer_rate), bits(again.max_steer_rate));
  EXPECT_EQ(bits(first.rms_upper_lean), bits(again.rms_upper_lean));
  // Another trial draws other noise.
  EXPECT_NE(bits(run_trial(point, {11, 2, 6}).rms_steer), bits(first.rms_steer));
  // The steering the plant carries moves at the rate it records and reaches each command by
  // the end of its interval (the record of x(3) is the ramp's rate, x(0) its end).
  ASSERT_GT(trace.size(), 3u);
  const double h = point.spec.trial.control_interval();
  for (std::size_t k = 1; k + 1 < trace.size() && k < 50; ++k) {
    EXPECT_NEAR(trace[k].state(0) - trace[k - 1].state(0), h * trace[k].state(3), 1e-12)
        << "interval " << k;
  }
}

TEST(BikebotTrial, GeometryIsUsed) {
  PointSpec heavier = bikebot_trial_point();
  heavier.model.bikebot.upper_mass = 60.0;
  EXPECT_NE(bits(run_trial(prepare_point(heavier), {1, 0, 0}).rms_cog_lean),
            bits(run_trial(prepare_point(bikebot_trial_point()), {1, 0, 0}).rms_cog_lean));
}

TEST(BikebotTrial, ParameterOutsideItsRangeIsRefusedNamingFieldAndRange) {
  PointSpec spec = bikebot_trial_point();
  spec.model.bikebot.trail = 2.0;
  spec.model.bikebot.upper_mass = 0.0;
  const std::vector<FieldError> errors = validate(spec);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].field, "bikebot_trail");
  EXPECT_EQ(errors[0].message, "bikebot_trail = 2: must be in [-1, 1]");
  EXPECT_EQ(errors[1].field, "bikebot_upper_mass");
  EXPECT_EQ(errors[1].message, "bikebot_upper_mass = 0: must be in (0, 1000]");
  EXPECT_THROW(prepare_point(spec), std::invalid_argument);
}

TEST(BikebotTrial, OfcIsRefusedNamingTheModel) {
  PointSpec spec = bikebot_trial_point();
  spec.controller.set_kind(ControllerKind::ofc);
  const std::vector<FieldError> errors = validate(spec);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "model");
  EXPECT_NE(errors[0].message.find("needs controller \"pd_delay\""), std::string::npos);
}

}  // namespace
}  // namespace bikeofc::core
