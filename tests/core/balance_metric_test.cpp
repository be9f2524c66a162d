// [W]'s balance metric (core/src/balance_metric.hpp) against a hand computation of [W] (11)
// on a recorded bikebot trial, and (12) as the mean of |F| over the trace.

#include "balance_metric.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/core/pd_rider_linearisation.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial.hpp"

namespace bikeofc::core {
namespace {

PointSpec rider_on_the_bikebot() {
  PointSpec spec;
  spec.model.kind = ModelKind::bikebot;
  spec.model.speed = 2.0;
  spec.trial.dt = 0.005;
  spec.trial.duration = 4.0;
  spec.trial.initial_lean = 0.01;
  spec.controller.set_kind(ControllerKind::pd_delay);
  spec.controller.pd_rider().rider = wang_yi_liu_subject(RiderSubject::A);
  return spec;
}

// (11) written out again from [W] with the geometry's own numbers (not BikebotConstants):
// l = 1.02, l_t = 0.08, epsilon = pi/10, m_b = 36.51, h_b = 0.55, l_b = 0.3, h_s = 1.0,
// l_s = 0.3, m_h = 45.29, h_h = 0.312, v = 2, g = 9.81.
double hand_f(double phi_b, double phi_h, double rate_b, double delta, double delta_rate) {
  const double l = 1.02, lt = 0.08, ce = std::cos(3.141592653589793 / 10), mb = 36.51, hb = 0.55,
               lb = 0.3, hs = 1.0, ls = 0.3, mh = 45.29, hh = 0.312, v = 2.0, g = 9.81;
  const double us = std::tan(delta), us_dot = delta_rate / std::pow(std::cos(delta), 2);
  const double psi_dot = v * ce * us / (l * std::cos(phi_b));  // (1)
  const double psi_ddot = v * ce / l *
                          (us_dot / std::cos(phi_b) +
                           us * std::sin(phi_b) * rate_b / std::pow(std::cos(phi_b), 2));  // (2)
  const double u_delta = -(mb * lb + mh * ls) * g * lt * ce * ce / l * us;                 // (3)
  const double a = phi_b, b = phi_b + phi_h;
  return -(mb * hb * hb * std::sin(a) * std::cos(a) +
           mh * (hh * hh * std::sin(b) * std::cos(b) + hs * hh * std::cos(2 * a + phi_h))) *
             psi_dot * psi_dot +
         (mb * hb * lb * std::cos(a) + mh * hs * ls * std::cos(a) + mh * hh * ls * std::cos(b)) *
             psi_ddot +
         (mb * hb * std::cos(a) + mh * hs * std::cos(a) + mh * hh * std::cos(b)) * v * psi_dot -
         (mb * hb * std::sin(a) + mh * hs * std::sin(a) + mh * hh * std::sin(b)) * g - u_delta;
}

TEST(BalanceMetric, EquationElevenMatchesAHandComputationOnARecordedTrace) {
  const PointSpec spec = rider_on_the_bikebot();
  std::vector<TraceSample> trace;
  run_trial_traced(prepare_point(spec), {1, 0, 0}, trace);
  ASSERT_GT(trace.size(), 100u);
  const BikebotConstants c = bikebot_constants(spec.model);
  double sum = 0.0, largest = 0.0;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    const auto& x = trace[k].state;
    const double hand = hand_f(x(1), x(2) - x(1), x(4), x(0), x(3));
    EXPECT_NEAR(bikebot_balance_torque(c, x(1), x(2) - x(1), x(4), x(0), x(3)), hand,
                1e-12 * (1.0 + std::abs(hand)))
        << "sample " << k;
    sum += std::abs(hand);
    largest = std::max(largest, std::abs(hand));
  }
  // The trace moves: the torque is not trivially zero.
  EXPECT_GT(largest, 1.0);
  // (12) over [h, N h]: the mean of |F| at the interval ends.
  EXPECT_NEAR(balance_metric(c, trace), sum / static_cast<double>(trace.size() - 1), 1e-12 * sum);
}

TEST(BalanceMetric, IsZeroUprightAndStraightAndOddInTheLean) {
  const BikebotConstants c = bikebot_constants(rider_on_the_bikebot().model);
  EXPECT_EQ(bikebot_balance_torque(c, 0, 0, 0, 0, 0), 0.0);
  // Leaning alone: gravity's torque, -(m_b h_b + m_h (h_s + h_h)) g sin(phi) for phi_h = 0.
  const double phi = 0.05;
  EXPECT_NEAR(bikebot_balance_torque(c, phi, 0, 0, 0, 0),
              -(36.51 * 0.55 + 45.29 * (1.0 + 0.312)) * 9.81 * std::sin(phi), 1e-9);
  EXPECT_NEAR(bikebot_balance_torque(c, -phi, 0, 0, 0, 0),
              -bikebot_balance_torque(c, phi, 0, 0, 0, 0), 1e-12);
}

TEST(BalanceMetric, TheTrialsBalanceMetricIsEquationTwelveOverItsTraceBitForBit) {
  // The loop sums |F| at each interval's end as balance_metric() does over the trace, with
  // the same function of the state and in the same order, so the two agree to the last bit:
  // trials that run to the end and trials that skid (tau3, tau4 + 0.1 s), both integrators.
  for (const IntegratorKind integrator : {IntegratorKind::rk4, IntegratorKind::dopri5}) {
    PointSpec spec = rider_on_the_bikebot();
    spec.trial.integrator = integrator;
    spec.trial.duration = 20.0;
    spec.controller.pd_rider().steering_actuation_delay = 0.1;
    const PreparedPoint point = prepare_point(spec);
    const BikebotConstants c = bikebot_constants(spec.model);
    int skids = 0;
    for (std::uint64_t trial = 0; trial < 4; ++trial) {
      std::vector<TraceSample> trace;
      const TrialResult traced = run_trial_traced(point, {2023, 0, trial}, trace);
      const TrialResult result = run_trial(point, {2023, 0, trial});
      ASSERT_TRUE(result.balance_metric.has_value());
      EXPECT_EQ(*result.balance_metric, balance_metric(c, trace)) << "trial " << trial;
      EXPECT_EQ(*traced.balance_metric, *result.balance_metric);
      EXPECT_EQ(trace.size() - 1, static_cast<std::size_t>(result.intervals));
      skids += result.skid;
    }
    EXPECT_GT(skids, 0);  // the sum up to a skid is covered
  }
}

TEST(BalanceMetric, TheSdpAndBdpTrialsHaveNone) {
  PointSpec sdp;
  sdp.trial.duration = 2.0;
  PointSpec bdp = sdp;
  bdp.model.kind = ModelKind::bdp;
  PointSpec rider = sdp;
  rider.model.speed = 2.0;
  rider.controller.set_kind(ControllerKind::pd_delay);
  for (const PointSpec& spec : {sdp, bdp, rider})
    EXPECT_FALSE(run_trial(prepare_point(spec), {1, 0, 0}).balance_metric.has_value());
}

TEST(SteeringActuationDelay, IsTau3AndTau4LongerBitForBit) {
  // [W]'s tau_s delays the steering: the trials and both stability analyses of tau_s are those
  // of the rider with tau3 + tau_s and tau4 + tau_s.
  PointSpec added = rider_on_the_bikebot();
  added.trial.duration = 10.0;
  added.controller.pd_rider().steering_actuation_delay = 0.13;
  PointSpec longer = added;
  longer.controller.pd_rider().steering_actuation_delay = 0.0;
  longer.controller.pd_rider().rider.delays.tau3 += 0.13;
  longer.controller.pd_rider().rider.delays.tau4 += 0.13;
  const TrialResult a = run_trial(prepare_point(added), {5, 1, 2});
  const TrialResult b = run_trial(prepare_point(longer), {5, 1, 2});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, run_trial(prepare_point(rider_on_the_bikebot()), {5, 1, 2}));
  EXPECT_EQ(discrete_stability(added).spectral_radius, discrete_stability(longer).spectral_radius);
  EXPECT_EQ(pd_rider_continuous_stability(added).roots.front(),
            pd_rider_continuous_stability(longer).roots.front());
}

}  // namespace
}  // namespace bikeofc::core
