// The psychometric model: its curve reaches the target at the threshold, its links invert,
// and the stimulus axis maps to u and back.

#include "bikeofc/analysis/psychometric.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bikeofc::analysis {
namespace {

class PsychometricLinks : public ::testing::TestWithParam<PsychometricLink> {};

TEST_P(PsychometricLinks, QuantileInvertsTheCdf) {
  for (const double p : {1e-6, 0.05, 0.5, 0.9, 1.0 - 1e-6}) {
    EXPECT_NEAR(link_cdf(GetParam(), link_quantile(GetParam(), p)), p, 1e-12 * (1.0 + p));
  }
}

TEST_P(PsychometricLinks, CurveReachesTheTargetAtTheThresholdInEitherDirection) {
  for (const SkidDirection direction : {SkidDirection::rising, SkidDirection::falling}) {
    const PsychometricCurve curve{{GetParam(), direction, 0.05}, 0.3, 40.0, 0.0, 0.0};
    EXPECT_NEAR(curve.skid_probability(0.3), 0.05, 1e-14);
    const double above = curve.skid_probability(0.4);
    const double below = curve.skid_probability(0.2);
    if (direction == SkidDirection::rising) {
      EXPECT_GT(above, 0.05);
      EXPECT_LT(below, 0.05);
    } else {
      EXPECT_LT(above, 0.05);
      EXPECT_GT(below, 0.05);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Links, PsychometricLinks,
                         ::testing::Values(PsychometricLink::logistic, PsychometricLink::weibull));

TEST(PsychometricCurve, LapsesBoundTheSkidProbability) {
  const PsychometricCurve curve{
      {PsychometricLink::logistic, SkidDirection::rising, 0.5}, 0.5, 50.0, 0.02, 0.03};
  EXPECT_NEAR(curve.skid_probability(-10.0), 0.02, 1e-12);
  EXPECT_NEAR(curve.skid_probability(10.0), 0.97, 1e-12);
}

TEST(StimulusAxis, LogAxisMapsGeometricMidpointToOneHalf) {
  const StimulusAxis axis{0.1, 10.0, AxisScale::log};
  EXPECT_NEAR(axis.to_unit(1.0), 0.5, 1e-15);
  EXPECT_NEAR(axis.from_unit(0.25), 0.1 * std::sqrt(10.0), 1e-14);
  EXPECT_FALSE(axis.error().has_value());
  EXPECT_TRUE((StimulusAxis{0.0, 1.0, AxisScale::log}.error().has_value()));
  EXPECT_TRUE((StimulusAxis{1.0, 1.0, AxisScale::linear}.error().has_value()));
}

TEST(PsychometricLink, NamesRoundTrip) {
  EXPECT_EQ(parse_psychometric_link("weibull"), PsychometricLink::weibull);
  EXPECT_EQ(parse_psychometric_link(to_string(PsychometricLink::logistic)),
            PsychometricLink::logistic);
  EXPECT_FALSE(parse_psychometric_link("probit").has_value());
}

}  // namespace
}  // namespace bikeofc::analysis
