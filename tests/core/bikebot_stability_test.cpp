// [W]'s PD rider on the rider-bikebot in linear stability (bikebot_rider_linearisation.hpp,
// MODEL.md section 7): the linearisation against the nonlinear plant and rider, the sampled
// loop against the trial, and the neutral loop's stability against long noise-free trials.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bikeofc/core/bikebot_rider_linearisation.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/core/pd_rider_linearisation.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial.hpp"
#include "lanes/lane_plants.hpp"
#include "width_one.hpp"

namespace bikeofc::core {
namespace {

PointSpec bikebot_point(RiderSubject subject = RiderSubject::A) {
  PointSpec spec;
  spec.model.kind = ModelKind::bikebot;
  spec.model.speed = 2.0;  // [W]'s riding speed
  spec.controller.set_kind(ControllerKind::pd_delay);
  spec.controller.pd_rider().rider = wang_yi_liu_subject(subject);
  spec.controller.noise = NoiseAmplitudes::uniform(0.01);
  return spec;
}

// A smooth small lean history X(t), consistent (its rates are its angles' derivatives), and
// its derivative X'(t).
struct History {
  double eps = 1e-6, w1 = 2.1, w2 = 3.4;
  Eigen::Vector4d at(double t) const {
    return eps * Eigen::Vector4d(std::sin(w1 * t + 0.3), 0.7 * std::cos(w2 * t),
                                 w1 * std::cos(w1 * t + 0.3), -0.7 * w2 * std::sin(w2 * t));
  }
  Eigen::Vector4d rate(double t) const {
    return eps * Eigen::Vector4d(w1 * std::cos(w1 * t + 0.3), -0.7 * w2 * std::sin(w2 * t),
                                 -w1 * w1 * std::sin(w1 * t + 0.3),
                                 -0.7 * w2 * w2 * std::cos(w2 * t));
  }
};

// The trial's 6-state from the lean state and the steering angle and rate.
State trial_state(const Eigen::Vector4d& X, double delta, double delta_rate) {
  State x;
  x << delta, X(0), X(1), delta_rate, X(2), X(3);
  return x;
}

TEST(BikebotStability, TheNeutralEquationIsTheNonlinearPlantAndRiderToFirstOrder) {
  // Along a small history, the nonlinear plant with the rider's laws (pd_feedback_terms on
  // the trial's 6-state, delta' from the history's derivatives) gives X'(t); the neutral
  // equation must give the same to relative O(eps).
  for (const RiderSubject subject : {RiderSubject::A, RiderSubject::D}) {
    PointSpec spec = bikebot_point(subject);
    const DelayEquation equation = bikebot_rider_delay_equation(spec);
    ASSERT_EQ(equation.neutral.size(), 1u);  // [W]'s D_2, at tau4 only
    EXPECT_EQ(equation.neutral[0].delay, spec.controller.pd_rider().rider.delays.tau4);
    const BikebotImposedSteerPlant bikebot(spec.model);
    const BikebotImposedSteerLanes<double> plant(bikebot);
    const auto terms = pd_feedback_terms(spec.controller.pd_rider().rider, spec.model.speed);
    const History history;
    for (const double t : {0.0, 0.37, 1.1}) {
      Input u = Input::Zero(), u_rate = Input::Zero();
      for (const PdFeedbackTerm& term : terms) {
        u += term.gain * trial_state(history.at(t - term.delay), 0.0, 0.0);
        u_rate += term.gain * trial_state(history.rate(t - term.delay), 0.0, 0.0);
      }
      const State rate =
          test::rate(plant, trial_state(history.at(t), u(0), u_rate(0)), Input(0.0, u(1)));
      const Eigen::Vector4d nonlinear(rate(1), rate(2), rate(4), rate(5));
      Eigen::Vector4d linear = equation.A0 * history.at(t);
      for (const DelayTerm& term : equation.terms)
        linear += term.matrix * history.at(t - term.delay);
      for (const DelayTerm& term : equation.neutral)
        linear -= term.matrix * history.rate(t - term.delay);
      EXPECT_LT((linear - nonlinear).norm(), 1e-5 * nonlinear.norm())
          << "subject " << to_string(subject) << " t " << t << "\n"
          << linear.transpose() << "\n"
          << nonlinear.transpose();
    }
  }
}

TEST(BikebotStability, TheLinearModelIsTheJacobianOfTheTrialsPlant) {
  const PointSpec spec = bikebot_point();
  const BikebotRiderLinearModel model = bikebot_rider_linear_model(spec);
  const BikebotImposedSteerPlant bikebot(spec.model);
  const BikebotImposedSteerLanes<double> plant(bikebot);
  const double step = 1e-6;
  constexpr std::array<int, 4> lean{1, 2, 4, 5};
  // Columns: the lean state's four, then delta (x(0)), delta' (x(3)) and u_h (z(1)).
  for (int column = 0; column < 7; ++column) {
    State plus = State::Zero(), minus = State::Zero();
    Input z_plus = Input::Zero(), z_minus = Input::Zero();
    if (column < 4) {
      plus(lean[column]) = step;
      minus(lean[column]) = -step;
    } else if (column < 6) {
      plus(column == 4 ? 0 : 3) = step;
      minus(column == 4 ? 0 : 3) = -step;
    } else {
      z_plus(1) = step;
      z_minus(1) = -step;
    }
    const State difference =
        (test::rate(plant, plus, z_plus) - test::rate(plant, minus, z_minus)) / (2 * step);
    for (int row = 0; row < 4; ++row) {
      const double expected = column < 4 ? model.A(row, column) : model.B(row, column - 4);
      EXPECT_NEAR(difference(lean[row]), expected, 1e-6 * (1.0 + std::abs(expected)))
          << "row " << row << " column " << column;
    }
  }
}

// A practically noise-free trial from a small lean follows the sampled loop's iterates: the
// loop matrix has the trial's timing and its steering ramp.
TEST(BikebotStability, SampledLoopIteratesReproduceTheNoiseFreeTrial) {
  PointSpec spec = bikebot_point(RiderSubject::B);
  spec.controller.noise = NoiseAmplitudes::uniform(1e-20);
  spec.trial.duration = 3.0;
  spec.trial.integrator = IntegratorKind::rk4;
  spec.trial.rk4_substeps = 20;
  const double lean = 1e-6;
  spec.trial.initial_lean = lean;
  std::vector<TraceSample> trace;
  run_trial_traced(prepare_point(spec), {1, 0, 0}, trace);
  const Eigen::MatrixXd loop = pd_rider_discrete_loop(spec);
  const BikebotRiderLinearModel model = bikebot_rider_linear_model(spec);
  const Eigen::Vector4d x0(lean, 0.0, 0.0, 0.0);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(loop.rows());
  s.head<4>() = x0;  // s(4), the steering angle, starts at 0
  Eigen::Index offset = 5;
  for (std::size_t t = 0; t < model.delays.size(); ++t) {
    for (int input = 0; input < 2; ++input) {
      if (model.gains[t].row(input).isZero(0.0)) continue;
      const int age = delay_intervals(model.delays[t], spec.trial.control_interval());
      s.segment(offset, age).setConstant(model.gains[t].row(input).dot(x0));
      offset += age;
    }
  }
  ASSERT_EQ(offset, loop.rows());
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    s = loop * s;
    const Eigen::Vector4d lean_state(trace[k].state(1), trace[k].state(2), trace[k].state(4),
                                     trace[k].state(5));
    worst = std::max(worst, (lean_state - s.head<4>()).cwiseAbs().maxCoeff());
    worst = std::max(worst, std::abs(trace[k].state(0) - s(4)));
    scale = std::max(scale, s.head<4>().cwiseAbs().maxCoeff());
  }
  EXPECT_GT(scale, lean);
  EXPECT_LT(worst, 1e-4 * scale) << "scale " << scale;
}

// Is a 200 s noise-free trial from phi_b = 0.01 rad settling (its size falls by half from
// 10-20 s to the last 10 s, or is at the noise floor) or not?
struct Settled {
  bool failed;
  double early_size, final_size;
};
Settled long_quiet_trial(PointSpec spec) {
  spec.controller.noise = NoiseAmplitudes::uniform(1e-12);
  spec.trial.duration = 200;
  spec.trial.integrator = IntegratorKind::rk4;
  spec.trial.rk4_substeps = 4;
  spec.trial.initial_lean = 0.01;
  std::vector<TraceSample> trace;
  const TrialResult result = run_trial_traced(prepare_point(spec), {1, 0, 0}, trace);
  if (result.skid || result.fell) return {true, 0.0, 0.0};
  const auto at = [&](double t) {
    return static_cast<std::size_t>(t / spec.trial.control_interval());
  };
  auto size = [&](std::size_t from, std::size_t to) {
    double out = 0.0;
    for (std::size_t k = from; k < to; ++k)
      out = std::max(out, trace[k].state.cwiseAbs().maxCoeff());
    return out;
  };
  return {false, size(at(10), at(20)), size(trace.size() - at(10), trace.size())};
}

// Both sides of the two boundaries in kb2 found by scanning the continuous (neutral) analysis,
// against the sampled analysis and long noise-free nonlinear trials. On [W]'s subject A
// (MODEL.md section 7 defaults) the loop is unstable at the published kb2, stable from about
// 3.5 kb2, and unstable again from about 5.6 kb2, where the difference operator's radius
// nears 1 (c_D -> 0) and the chain of roots near c_D crosses; from about 5.7 kb2 the radius
// exceeds 1 and the neutral part alone rules stability out. The trial's ramp and rounded delays lag
// the steering by up to h; at the default h = 0.02 s that moves the sampled loop's boundary
// well away from the continuous one (docs/MODEL.md section 7), so these trials run at
// h = 0.002 s.
TEST(BikebotStability, NeutralStabilityAgreesWithLongNoiseFreeTrialsAcrossTheBoundaries) {
  PointSpec base = bikebot_point();
  base.trial.dt = 0.001;
  const double kb2 = base.controller.pd_rider().rider.gains.kb2;
  auto with_kb2 = [&](double factor) {
    PointSpec spec = base;
    spec.controller.pd_rider().rider.gains.kb2 = factor * kb2;
    return spec;
  };
  auto continuous = [&](double factor) { return pd_rider_continuous_stability(with_kb2(factor)); };
  // The factors on a grid where the continuous verdict changes.
  std::vector<double> boundaries;
  double previous = 0.2;
  bool previous_stable = continuous(previous).stable;
  EXPECT_FALSE(previous_stable);
  for (double factor = 0.25; factor <= 8.0; factor += 0.05) {
    const bool stable = continuous(factor).stable;
    if (stable != previous_stable) boundaries.push_back(0.5 * (previous + factor));
    previous = factor;
    previous_stable = stable;
  }
  ASSERT_EQ(boundaries.size(), 2u);
  // Low-frequency roots cross at the first, the chain that accumulates at c_D at the second;
  // 3% beyond it the difference operator itself is unstable.
  EXPECT_LT(std::abs(continuous(boundaries[0]).roots.front().imag()), 8.0);
  EXPECT_GT(std::abs(continuous(boundaries[1]).roots.front().imag()), 12.0);
  EXPECT_TRUE(continuous(boundaries[1] - 0.05).difference.stable);
  EXPECT_FALSE(continuous(1.03 * boundaries[1]).difference.stable);
  for (const double factor :
       {0.85 * boundaries[0], 1.15 * boundaries[0], 0.97 * boundaries[1], 1.03 * boundaries[1]}) {
    const PointSpec spec = with_kb2(factor);
    const PointStability analysis = point_stability(spec);
    const bool stable = analysis.continuous->stable;
    EXPECT_EQ(stable, factor > boundaries[0] && factor < boundaries[1]) << factor;
    EXPECT_EQ(analysis.sampled.stable, stable) << "kb2 factor " << factor;
    EXPECT_LT(analysis.continuous->residual, 1e-10);
    const Settled trial = long_quiet_trial(spec);
    if (stable) {
      EXPECT_FALSE(trial.failed) << factor;
      EXPECT_LT(trial.final_size, std::max(0.5 * trial.early_size, 1e-4)) << factor;
    } else {
      EXPECT_TRUE(trial.failed || trial.final_size > 2 * trial.early_size)
          << "kb2 factor " << factor << ": sizes " << trial.early_size << " -> "
          << trial.final_size;
    }
  }
}

TEST(BikebotStability, TheDifferenceOperatorIsTheSteeringRateGainsThroughTheYawAcceleration) {
  // One neutral term: its companion radius is |c4|, c4 = g_rate(tau4) b_rate (the rank-one
  // D_2 of [W] (9)); a large enough steering-rate gain makes it exceed 1 and the loop
  // unstable whatever the rest.
  PointSpec spec = bikebot_point();
  const BikebotRiderLinearModel model = bikebot_rider_linear_model(spec);
  const double c4 = model.gains[4].row(0).dot(model.B.col(1));
  const CharacteristicRoots roots = pd_rider_continuous_stability(spec);
  EXPECT_EQ(roots.difference.check, DifferenceOperatorCheck::companion);
  EXPECT_NEAR(roots.difference.radius, std::abs(c4), 1e-12 * (1.0 + std::abs(c4)));
  EXPECT_NEAR(roots.difference.abscissa, std::log(std::abs(c4)) / model.delays[4], 1e-9);
  spec.controller.pd_rider().rider.gains.kb2 *= 1.05 / std::abs(c4);  // c4 is linear in them
  spec.controller.pd_rider().rider.gains.kb4 *= 1.05 / std::abs(c4);
  const CharacteristicRoots beyond = pd_rider_continuous_stability(spec);
  EXPECT_FALSE(beyond.difference.stable);
  EXPECT_FALSE(beyond.stable);
  EXPECT_FALSE(point_stability(spec).continuous->stable);
}

}  // namespace
}  // namespace bikeofc::core
