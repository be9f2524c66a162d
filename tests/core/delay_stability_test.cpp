// Sensorimotor delays (MODEL.md section 5): the delay lines, the delayed trial, the linear
// stability of the delayed discrete loop, and the characteristic roots of delay equations.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "bikeofc/core/characteristic_roots.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial.hpp"
#include "discretisation.hpp"
#include "lanes/delay_line.hpp"
#include "linearisation.hpp"
#include "ofc_loop_matrix.hpp"
#include "spectral_radius.hpp"

namespace bikeofc::core {
namespace {

TEST(DelayLine, ReturnsTheValuePushedDelayStepsEarlierAndItsInitialValueBefore) {
  DelayLine<int, 8> line(3, -1);
  EXPECT_EQ(line.step(10), -1);
  EXPECT_EQ(line.step(11), -1);
  EXPECT_EQ(line.step(12), -1);
  EXPECT_EQ(line.step(13), 10);
  EXPECT_EQ(line.ago(1), 13);
  EXPECT_EQ(line.ago(3), 11);
  for (int i = 14; i < 40; ++i) EXPECT_EQ(line.step(i), i - 3);
  DelayLine<int, 8> none(0, -1);
  EXPECT_EQ(none.step(5), 5);
  DelayLine<int, 8> full(8, 0);
  for (int i = 1; i <= 20; ++i) EXPECT_EQ(full.step(i), i > 8 ? i - 8 : 0);
}

TEST(Delays, AreRoundedToTheNearestControlInterval) {
  EXPECT_EQ(delay_intervals(0.0, 0.02), 0);
  EXPECT_EQ(delay_intervals(0.1, 0.02), 5);
  EXPECT_EQ(delay_intervals(0.029, 0.02), 1);
  EXPECT_EQ(delay_intervals(0.03, 0.02), 2);  // a half rounds away from zero
  EXPECT_EQ(delay_intervals(2.0, 0.02), 100);
}

TEST(Delays, OutOfRangeDelaysAreRefusedNamingTheField) {
  PointSpec spec;
  spec.controller.ofc().motor_delay = 2.5;
  std::vector<FieldError> errors = validate(spec);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "motor_delay");
  EXPECT_EQ(errors[0].message, "motor_delay = 2.5: must be in [0, 2]");
  spec = PointSpec{};
  spec.controller.ofc().sensory_delay = -0.1;
  ASSERT_EQ(validate(spec).size(), 1u);
  EXPECT_EQ(validate(spec)[0].field, "sensory_delay");
  // More intervals than the delay lines hold: 0.5 s at dt = 0.001 is 250 intervals.
  spec = PointSpec{};
  spec.trial.dt = 0.001;
  spec.controller.ofc().sensory_delay = 0.5;
  errors = validate(spec);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "sensory_delay");
  EXPECT_NE(errors[0].message.find("250 control intervals"), std::string::npos)
      << errors[0].message;
  spec = PointSpec{};
  spec.controller.ofc().motor_delay = 2.0;
  spec.controller.ofc().sensory_delay = 2.0;
  EXPECT_TRUE(validate(spec).empty());
}

TEST(DelayedTrial, IsDeterministicAndDelaysAndCompensationChangeIt) {
  PointSpec spec;
  spec.trial.duration = 10;
  const TrialResult undelayed = run_trial(prepare_point(spec), {1, 0, 0});
  spec.controller.ofc().motor_delay = 0.06;
  spec.controller.ofc().sensory_delay = 0.04;
  const PreparedPoint naive = prepare_point(spec);
  spec.controller.ofc().delay_compensation = DelayCompensation::predictive;
  const PreparedPoint predictive = prepare_point(spec);
  const TrialResult a = run_trial(naive, {1, 0, 0});
  EXPECT_EQ(a.rms_cog_lean, run_trial(naive, {1, 0, 0}).rms_cog_lean);
  const TrialResult b = run_trial(predictive, {1, 0, 0});
  EXPECT_NE(a.rms_cog_lean, undelayed.rms_cog_lean);
  EXPECT_NE(a.rms_cog_lean, b.rms_cog_lean);
  EXPECT_FALSE(b.skid);
  // The traced trial is the same trial.
  std::vector<TraceSample> trace;
  EXPECT_EQ(run_trial_traced(predictive, {1, 0, 0}, trace).rms_cog_lean, b.rms_cog_lean);
}

// ---------------------------------------------------------------------------------------
// (a) Discrete loop.

constexpr DelayCompensation every_compensation[] = {
    DelayCompensation::naive, DelayCompensation::predictive, DelayCompensation::predictive_printed,
    DelayCompensation::predictive_from_measurement};

struct DelayCase {
  const char* name;
  ModelKind model;
  double speed_fraction;
  KalmanForm kalman;
};

PointSpec point_of(const DelayCase& c) {
  PointSpec spec;
  spec.model.kind = c.model;
  spec.controller.speed_fraction = c.speed_fraction;
  spec.controller.ofc().kalman_form = c.kalman;
  if (c.model == ModelKind::bdp) spec.controller.noise = NoiseAmplitudes::uniform(0.1944);
  return spec;
}

double radius_of(const Eigen::MatrixXd& matrix) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(matrix, false).eigenvalues().cwiseAbs().maxCoeff();
}

class UndelayedLoop : public ::testing::TestWithParam<DelayCase> {};

// The implemented undelayed loop, with xhat_k the estimator state after interval k and
// u_k = -M xhat_k: xhat_k = F xhat_{k-1} + G x_k, where (predictor form, [M]'s u_prev)
// F = Ah - Bh M - L, G = L, or (current form) F = (I - K)(Ah - Bh M), G = K; and
// x_{k+1} = Ap x_k - Bp M xhat_k with the plant's own (Ap, Bp). On (x_k, xhat_{k-1}):
//   [[Ap - Bp M G, -Bp M F], [G, F]].
// (Not the textbook LQG matrix [[Ah, -Bh M], [L, Ah - Bh M - L]]: [M]'s update uses u_prev.)
TEST_P(UndelayedLoop, AugmentedMatrixHasTheSpectralRadiusOfTheHandDerivedLoop) {
  const PointSpec spec = point_of(GetParam());
  const LqgDesign d = design_lqg(spec);
  const double h = spec.trial.control_interval();
  const LinearStateSpace plant = linearise(spec.model, spec.model.speed);
  const DiscretisedSystem p = discretise(plant.A, plant.B, Eigen::MatrixXd::Zero(6, 6), h);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd F = spec.controller.ofc().kalman_form == KalmanForm::predictor
                                ? Eigen::MatrixXd(d.Ah - d.Bh * d.lqr_gain - d.kalman_gain)
                                : Eigen::MatrixXd((I - d.kalman_gain) * (d.Ah - d.Bh * d.lqr_gain));
  const Eigen::MatrixXd G = d.kalman_gain;
  Eigen::MatrixXd expected(12, 12);
  expected << p.Ah - p.Bh * d.lqr_gain * G, -p.Bh * d.lqr_gain * F, G, F;

  for (DelayCompensation compensation : every_compensation) {
    PointSpec s = spec;
    s.controller.ofc().delay_compensation = compensation;
    const DelayedLoop loop = delayed_closed_loop(s, d);
    ASSERT_EQ(loop.matrix.rows(), 14);  // x, xhat, u_{k-1}
    EXPECT_NEAR(radius_of(loop.matrix), radius_of(expected), 1e-12) << to_string(compensation);
    // [M] study 3: at speed_fraction 0.9 even the undelayed loop is linearly unstable.
    if (GetParam().speed_fraction == 1.0) {
      EXPECT_LT(radius_of(loop.matrix), 1.0);
    }
    EXPECT_EQ(discrete_stability(s).spectral_radius, spectral_radius(loop.matrix));
  }
  // With a correct internal model, [M]'s loop and the textbook LQG loop are both stable but
  // have different spectra; this is why the exact matrix above is the one tested.
  if (GetParam().speed_fraction == 1.0 &&
      spec.controller.ofc().kalman_form == KalmanForm::predictor) {
    Eigen::MatrixXd textbook(12, 12);
    textbook << d.Ah, -d.Bh * d.lqr_gain, d.kalman_gain, d.Ah - d.Bh * d.lqr_gain - d.kalman_gain;
    EXPECT_LT(radius_of(textbook), 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    ModelsAndForms, UndelayedLoop,
    ::testing::Values(DelayCase{"sdp", ModelKind::sdp, 1.0, KalmanForm::predictor},
                      DelayCase{"sdp_current", ModelKind::sdp, 1.0, KalmanForm::current},
                      DelayCase{"sdp_speed_fraction_0_9", ModelKind::sdp, 0.9,
                                KalmanForm::predictor},
                      DelayCase{"bdp", ModelKind::bdp, 1.0, KalmanForm::predictor},
                      DelayCase{"bdp_current", ModelKind::bdp, 1.0, KalmanForm::current}),
    [](const auto& info) { return std::string(info.param.name); });

DiscreteStability stability_at(PointSpec spec, DelayCompensation compensation, int motor,
                               int sensory) {
  const double h = spec.trial.control_interval();
  spec.controller.ofc().delay_compensation = compensation;
  spec.controller.ofc().motor_delay = motor * h;
  spec.controller.ofc().sensory_delay = sensory * h;
  return discrete_stability(spec);
}

// With an exact internal model, predictive OFC is certainty-equivalent LQG on the predicted
// state: its spectrum is that of Ah - Bh M and Ah - L C (plus zeros from the delay lines),
// whatever the delay (docs/DELAYS-DERIVATION.md). Naive OFC degrades with the total delay.
TEST(DelayedLoop, PredictiveCompensationKeepsTheLqgSpectrumAndBeatsNaive) {
  for (ModelKind model : {ModelKind::sdp, ModelKind::bdp}) {
    const PointSpec spec = point_of({"", model, 1.0, KalmanForm::predictor});
    const LqgDesign d = design_lqg(spec);
    const double lqg =
        std::max(radius_of(d.Ah - d.Bh * d.lqr_gain), radius_of(d.Ah - d.kalman_gain));
    for (auto [motor, sensory] :
         {std::pair{1, 0}, std::pair{0, 1}, std::pair{5, 0}, std::pair{0, 5}, std::pair{3, 3},
          std::pair{20, 10}, std::pair{100, 0}}) {  // 2 s: needs the balancing in spectral_radius
      const DiscreteStability naive = stability_at(spec, DelayCompensation::naive, motor, sensory);
      const DiscreteStability predictive =
          stability_at(spec, DelayCompensation::predictive, motor, sensory);
      SCOPED_TRACE(std::string(to_string(model)) + " motor " + std::to_string(motor) + " sensory " +
                   std::to_string(sensory));
      EXPECT_EQ(naive.motor_intervals, motor);
      EXPECT_EQ(naive.sensory_intervals, sensory);
      EXPECT_NEAR(predictive.spectral_radius, lqg, 1e-6);
      if (motor + sensory >= 5) {
        EXPECT_LT(predictive.spectral_radius, naive.spectral_radius);
      }
    }
  }
}

// The naive loop depends on the total delay only (the delays commute in a linear loop).
TEST(DelayedLoop, NaiveLoopDependsOnlyOnTheTotalDelay) {
  const PointSpec spec = point_of({"", ModelKind::sdp, 1.0, KalmanForm::predictor});
  const double a = stability_at(spec, DelayCompensation::naive, 4, 0).spectral_radius;
  EXPECT_NEAR(stability_at(spec, DelayCompensation::naive, 0, 4).spectral_radius, a, 1e-9);
  EXPECT_NEAR(stability_at(spec, DelayCompensation::naive, 2, 2).spectral_radius, a, 1e-9);
}

// The printed-update variant differs from predictive OFC only in the age of the command its
// update applies: 1 against T (predictor form). At a total delay of one interval both are 1,
// so the loops are the same matrix; beyond, the printed update's input lag makes the loop
// lose the separation spectrum that predictive OFC keeps.
TEST(DelayedLoop, PrintedUpdateMatchesPredictiveAtOneIntervalAndDiffersBeyond) {
  for (ModelKind model : {ModelKind::sdp, ModelKind::bdp}) {
    const PointSpec spec = point_of({"", model, 1.0, KalmanForm::predictor});
    const LqgDesign d = design_lqg(spec);
    auto loop_at = [&](DelayCompensation compensation, int motor, int sensory) {
      PointSpec s = spec;
      s.controller.ofc().delay_compensation = compensation;
      s.controller.ofc().motor_delay = motor * s.trial.control_interval();
      s.controller.ofc().sensory_delay = sensory * s.trial.control_interval();
      return delayed_closed_loop(s, d).matrix;
    };
    EXPECT_EQ(loop_at(DelayCompensation::predictive_printed, 1, 0),
              loop_at(DelayCompensation::predictive, 1, 0));
    EXPECT_EQ(loop_at(DelayCompensation::predictive_printed, 0, 1),
              loop_at(DelayCompensation::predictive, 0, 1));
    const double lqg =
        std::max(radius_of(d.Ah - d.Bh * d.lqr_gain), radius_of(d.Ah - d.kalman_gain));
    const double printed =
        stability_at(spec, DelayCompensation::predictive_printed, 5, 3).spectral_radius;
    EXPECT_GT(std::abs(printed - lqg), 1e-4) << to_string(model);
    // Far enough, the printed update is unstable where predictive OFC is not.
    EXPECT_FALSE(stability_at(spec, DelayCompensation::predictive_printed, 30, 0).stable);
    EXPECT_TRUE(stability_at(spec, DelayCompensation::predictive, 30, 0).stable);
  }
}

// The third reading, [M]'s printed update at the measurement's instant (a = T + 1, H = T;
// DELAYS-DERIVATION section 4b). Its linear edges are those of an independent derivation
// (issue 29): stable at 0.18 s, unstable from 0.20 s (SDP) and 0.22 s (BDP), whether the
// delay is motor, sensory or split. In the current form it is the product's predictive OFC.
TEST(DelayedLoop, FromMeasurementReadingLosesStabilityAtTheIndependentlyDerivedEdges) {
  const double h = PointSpec{}.trial.control_interval();
  for (auto [model, last_stable] :
       {std::pair{ModelKind::sdp, 0.18}, std::pair{ModelKind::bdp, 0.20}}) {
    const PointSpec spec = point_of({"", model, 1.0, KalmanForm::predictor});
    const int stable_total = static_cast<int>(std::lround(last_stable / h));
    for (int total : {stable_total, stable_total + 1}) {
      const DiscreteStability motor =
          stability_at(spec, DelayCompensation::predictive_from_measurement, total, 0);
      SCOPED_TRACE(std::string(to_string(model)) + " total " + std::to_string(total) + " radius " +
                   std::to_string(motor.spectral_radius));
      EXPECT_EQ(motor.stable, total == stable_total);
      const DiscreteStability sensory =
          stability_at(spec, DelayCompensation::predictive_from_measurement, 0, total);
      const DiscreteStability split = stability_at(
          spec, DelayCompensation::predictive_from_measurement, total / 2, total - total / 2);
      EXPECT_NEAR(sensory.spectral_radius, motor.spectral_radius, 1e-9);
      EXPECT_NEAR(split.spectral_radius, motor.spectral_radius, 1e-9);
    }
    // Every total below the edge is stable too.
    for (int total = 1; total < stable_total; ++total) {
      EXPECT_TRUE(
          stability_at(spec, DelayCompensation::predictive_from_measurement, total, 0).stable)
          << to_string(model) << " total " << total;
    }
    // The current form's update already steps from the measurement's instant: the same loop
    // as predictive OFC, matrix for matrix.
    const PointSpec current = point_of({"", model, 1.0, KalmanForm::current});
    const LqgDesign d = design_lqg(current);
    auto loop_at = [&](DelayCompensation compensation) {
      PointSpec s = current;
      s.controller.ofc().delay_compensation = compensation;
      s.controller.ofc().motor_delay = 3 * h;
      s.controller.ofc().sensory_delay = 2 * h;
      return delayed_closed_loop(s, d).matrix;
    };
    EXPECT_EQ(loop_at(DelayCompensation::predictive_from_measurement),
              loop_at(DelayCompensation::predictive));
  }
}

// The BDP plant is linear, so a practically noise-free trial must follow the augmented
// matrix's iterates: this ties the matrix to the trial loop's code, not only to its spec.
TEST(DelayedLoop, MatrixIteratesReproduceTheNoiseFreeLinearTrial) {
  for (KalmanForm form : {KalmanForm::predictor, KalmanForm::current}) {
    for (DelayCompensation compensation : every_compensation) {
      PointSpec spec = point_of({"", ModelKind::bdp, 1.0, form});
      spec.controller.ofc().delay_compensation = compensation;
      spec.controller.ofc().motor_delay = 3 * spec.trial.control_interval();
      spec.controller.ofc().sensory_delay = 2 * spec.trial.control_interval();
      spec.controller.noise = NoiseAmplitudes::uniform(1e-20);
      spec.trial.duration = 2.0;
      spec.trial.integrator = IntegratorKind::rk4;
      spec.trial.rk4_substeps = 50;
      spec.trial.initial_lean = 0.01;
      const PreparedPoint point = prepare_point(spec);
      std::vector<TraceSample> trace;
      run_trial_traced(point, {1, 0, 0}, trace);
      const DelayedLoop loop = delayed_closed_loop(spec, point.design());
      Eigen::VectorXd s = Eigen::VectorXd::Zero(loop.matrix.rows());
      s(1) = 0.01;
      for (int age = 1; age <= loop.sensory_intervals; ++age) s(12 + 6 * (age - 1) + 1) = 0.01;
      double worst = 0.0, scale = 0.0;
      for (std::size_t k = 1; k < trace.size(); ++k) {
        s = loop.matrix * s;
        worst = std::max(worst, (trace[k].state - s.head<6>()).cwiseAbs().maxCoeff());
        scale = std::max(scale, s.head<6>().cwiseAbs().maxCoeff());
      }
      EXPECT_LT(worst, 1e-7 * scale)
          << to_string(form) << " " << to_string(compensation) << " scale " << scale;
      EXPECT_GT(scale, 0.005);
    }
  }
}

// A long, practically noise-free trial started at phi1 = 0.01 rad: does it return upright?
// Uniform noise scales Sigma_h and Psi_h alike, so the design (and the linear analysis) is
// the same as at the study noise.
struct SettledDelayedTrial {
  bool skid;
  double early_size;  // max |x| over 10 s to 20 s (0 when it skidded first)
  double final_size;  // max |x| over the last 10 s
};
SettledDelayedTrial long_quiet_delayed_trial(PointSpec spec, DelayCompensation compensation,
                                             int motor, double initial_lean = 0.01) {
  spec.controller.noise = NoiseAmplitudes::uniform(1e-12);
  spec.controller.ofc().delay_compensation = compensation;
  spec.controller.ofc().motor_delay = motor * spec.trial.control_interval();
  spec.trial.duration = 200;
  spec.trial.integrator = IntegratorKind::rk4;
  spec.trial.rk4_substeps = 4;
  spec.trial.initial_lean = initial_lean;
  std::vector<TraceSample> trace;
  const TrialResult result = run_trial_traced(prepare_point(spec), {1, 0, 0}, trace);

  auto size = [&](std::size_t from, std::size_t to) {
    double out = 0.0;
    for (std::size_t k = from; k < to; ++k)
      out = std::max(out, trace[k].state.cwiseAbs().maxCoeff());
    return out;
  };
  if (result.skid) return {true, 0.0, 0.0};
  return {false, size(500, 1000), size(trace.size() - 500, trace.size())};
}

TEST(DelayedLoop, LinearStabilityAgreesWithLongNoiseFreeSimulationsAcrossTheBoundary) {
  for (ModelKind model : {ModelKind::sdp, ModelKind::bdp}) {
    // Predictive OFC with an exact internal model is stable at every delay; with the speed
    // underestimated by 5% it has a boundary too.
    // Printed-update predictive OFC loses stability with delay even with an exact model, and
    // so does the from-measurement reading. Started at 0.01 rad, the SDP's from-measurement
    // loop one interval inside its edge (radius 0.9968) swings beyond the skid curvature
    // (0.44 against 0.397 1/m, at 2.8 s) before it decays: a nonlinear transient, not the
    // linear question, so that reading starts at 0.003 rad (peak 0.08 1/m).
    struct Reading {
      DelayCompensation compensation;
      double speed_fraction, initial_lean;
    };
    for (auto [compensation, speed_fraction, initial_lean] :
         {Reading{DelayCompensation::naive, 1.0, 0.01},
          Reading{DelayCompensation::predictive, 0.95, 0.01},
          Reading{DelayCompensation::predictive_printed, 1.0, 0.01},
          Reading{DelayCompensation::predictive_from_measurement, 1.0, 0.003}}) {
      const PointSpec spec = point_of({"", model, speed_fraction, KalmanForm::predictor});
      // The first motor delay (in intervals) at which the linear loop is unstable.
      int boundary = -1;
      for (int motor = 1; motor <= 60 && boundary < 0; ++motor) {
        if (!stability_at(spec, compensation, motor, 0).stable) boundary = motor;
      }
      ASSERT_GT(boundary, 1) << to_string(model) << " " << to_string(compensation);
      const SettledDelayedTrial stable =
          long_quiet_delayed_trial(spec, compensation, boundary - 1, initial_lean);
      const SettledDelayedTrial unstable =
          long_quiet_delayed_trial(spec, compensation, boundary, initial_lean);
      const double r_stable = stability_at(spec, compensation, boundary - 1, 0).spectral_radius;
      const double r_unstable = stability_at(spec, compensation, boundary, 0).spectral_radius;
      SCOPED_TRACE(std::string(to_string(model)) + " " + to_string(compensation) +
                   " speed_fraction " + std::to_string(speed_fraction) + " boundary " +
                   std::to_string(boundary) + " radii " + std::to_string(r_stable) + " " +
                   std::to_string(r_unstable));
      // Stable: decays over the 180 s between the windows (by r^9000 in the linear loop)
      // Unstable: skids, or grows (the SDP's nonlinearity may hold it in a limit cycle).
      EXPECT_FALSE(stable.skid);
      // (or has already reached the floor of the 1e-12 noise, far below the 0.01 offset).
      EXPECT_LT(stable.final_size, std::max(0.5 * stable.early_size, 1e-4));
      EXPECT_TRUE(unstable.skid || unstable.final_size > 2 * unstable.early_size)
          << "sizes " << unstable.early_size << " -> " << unstable.final_size;
    }
  }
}

// ---------------------------------------------------------------------------------------
// (b) Delay equations.

DelayEquation scalar_delay(double tau) {
  DelayEquation equation;
  equation.A0 = Eigen::MatrixXd::Zero(1, 1);
  equation.terms.push_back({Eigen::MatrixXd::Constant(1, 1, -1.0), tau});
  return equation;
}

TEST(DelayEquation, RightmostRootsOfUnitNegativeFeedbackAtTauOneAreKnown) {
  const CharacteristicRoots roots = rightmost_roots(scalar_delay(1.0));
  ASSERT_GE(roots.roots.size(), 2u);
  EXPECT_NEAR(roots.roots[0].real(), -0.31813, 1e-5);
  EXPECT_NEAR(std::abs(roots.roots[0].imag()), 1.33724, 1e-5);
  EXPECT_NEAR(roots.roots[1].real(), -0.31813, 1e-5);
  EXPECT_NEAR(roots.roots[0].imag(), -roots.roots[1].imag(), 1e-10);
  EXPECT_TRUE(roots.stable);
  EXPECT_LT(roots.residual, 1e-12);
  // And they solve s + exp(-s) = 0 to machine precision.
  EXPECT_LT(std::abs(roots.roots[0] + std::exp(-roots.roots[0])), 1e-13);
}

TEST(DelayEquation, UnitNegativeFeedbackIsStableJustBelowHalfPiAndUnstableJustAbove) {
  const double critical = std::numbers::pi / 2;
  const CharacteristicRoots below = rightmost_roots(scalar_delay(critical - 1e-3));
  const CharacteristicRoots above = rightmost_roots(scalar_delay(critical + 1e-3));
  EXPECT_TRUE(below.stable) << below.spectral_abscissa;
  EXPECT_FALSE(above.stable) << above.spectral_abscissa;
  // At the boundary the rightmost pair is +-i (s = i: i + exp(-i pi/2) = 0).
  const CharacteristicRoots at = rightmost_roots(scalar_delay(critical));
  EXPECT_NEAR(at.spectral_abscissa, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(at.roots[0].imag()), 1.0, 1e-12);
}

TEST(DelayEquation, SeveralDelaysAndMatricesAgreeWithTheCharacteristicEquation) {
  // x' = A0 x + A1 x(t - 0.3) + A2 x(t - 1), 2 states: every returned root solves det = 0.
  DelayEquation equation;
  equation.A0 = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, -1.0, -0.2).finished();
  equation.terms.push_back({(Eigen::MatrixXd(2, 2) << 0.0, 0.0, -0.5, 0.0).finished(), 0.3});
  equation.terms.push_back({(Eigen::MatrixXd(2, 2) << 0.1, 0.0, 0.0, -0.3).finished(), 1.0});
  const CharacteristicRoots roots = rightmost_roots(equation, 40, 6);
  ASSERT_FALSE(roots.roots.empty());
  for (const std::complex<double>& s : roots.roots) {
    Eigen::MatrixXcd delta =
        s * Eigen::MatrixXcd::Identity(2, 2) - equation.A0.cast<std::complex<double>>();
    for (const DelayTerm& term : equation.terms)
      delta -= std::exp(-s * term.delay) * term.matrix.cast<std::complex<double>>();
    EXPECT_LT(std::abs(delta.determinant()), 1e-10 * (1.0 + std::norm(s))) << s;
  }
  // Without delays it is the ODE's eigenvalues.
  DelayEquation ode;
  ode.A0 = equation.A0;
  EXPECT_NEAR(rightmost_roots(ode).spectral_abscissa, -0.1, 1e-12);
  // Bad input is refused.
  DelayEquation bad = scalar_delay(0.0);
  EXPECT_THROW(rightmost_roots(bad), std::invalid_argument);
}

}  // namespace
}  // namespace bikeofc::core
