// [W]'s delayed PD rider (MODEL.md section 5): the subject tables, its laws, the trial with
// the steering angle imposed, and its linear stability in sampled and continuous time.

#include "bikeofc/core/pd_rider.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "bikeofc/core/pd_rider_linearisation.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

PointSpec rider_point(RiderSubject subject = RiderSubject::A) {
  PointSpec spec;
  spec.model.speed = 2.0;  // [W]'s riders rode at 1.7 to 2.3 m/s
  spec.controller.set_kind(ControllerKind::pd_delay);
  spec.controller.pd_rider().rider = wang_yi_liu_subject(subject);
  return spec;
}

TEST(PdRider, SubjectTablesAreWangYiLiusTablesOneAndTwo) {
  const nlohmann::json table = test::reference("wang_yi_liu_tables.json");
  for (RiderSubject subject : rider_subjects) {
    const std::string name = to_string(subject);
    const PdRider rider = wang_yi_liu_subject(subject);
    const nlohmann::json& gains = table.at("gains_mean_sd").at(name);
    const nlohmann::json& delays = table.at("delays_ms_mean_sd").at(name);
    const PdRiderGains& k = rider.gains;
    const std::pair<const char*, double> expected_gains[] = {
        {"kh0", k.kh0}, {"kh1", k.kh1}, {"kh2", k.kh2}, {"kh3", k.kh3}, {"kh4", k.kh4},
        {"kb1", k.kb1}, {"kb2", k.kb2}, {"kb3", k.kb3}, {"kb4", k.kb4}};
    for (const auto& [field, value] : expected_gains) {
      EXPECT_EQ(value, gains.at(field).at(0).get<double>()) << name << " " << field;
    }
    const PdRiderDelays& d = rider.delays;
    const std::pair<const char*, double> expected_delays[] = {
        {"tau1", d.tau1}, {"tau2", d.tau2}, {"tau3", d.tau3}, {"tau4", d.tau4}};
    for (const auto& [field, value] : expected_delays) {
      EXPECT_DOUBLE_EQ(value, delays.at(field).at(0).get<double>() / 1000.0)
          << name << " " << field;
    }
    EXPECT_EQ(matching_subject(rider), subject);
    EXPECT_EQ(parse_rider_subject(name), subject);
  }
  PdRider custom = wang_yi_liu_subject(RiderSubject::B);
  custom.gains.kb2 += 0.01;
  EXPECT_FALSE(matching_subject(custom).has_value());
}

// [W] Fig 11's three parameter sets, formed again here from the reference tables: the mean
// of the five riders' gains and delays, and the gains moved by one pooled standard deviation
// (each rider's variance plus the spread of the riders' means, equal weights).
TEST(PdRider, FigureElevenSetsAreTheRidersMeanAndOnePooledSdEitherSide) {
  const nlohmann::json table = test::reference("wang_yi_liu_tables.json");
  const PdRider mean = wang_yi_liu_subject(RiderSubject::mean);
  const PdRider below = wang_yi_liu_subject(RiderSubject::mean_minus_sd);
  const PdRider above = wang_yi_liu_subject(RiderSubject::mean_plus_sd);
  const PdRiderGains sd = wang_yi_liu_pooled_gain_sd();
  const std::pair<const char*, double PdRiderGains::*> gains[] = {
      {"kh0", &PdRiderGains::kh0}, {"kh1", &PdRiderGains::kh1}, {"kh2", &PdRiderGains::kh2},
      {"kh3", &PdRiderGains::kh3}, {"kh4", &PdRiderGains::kh4}, {"kb1", &PdRiderGains::kb1},
      {"kb2", &PdRiderGains::kb2}, {"kb3", &PdRiderGains::kb3}, {"kb4", &PdRiderGains::kb4}};
  for (const auto& [field, member] : gains) {
    std::vector<double> means, sds;
    for (const auto& [subject, row] : table.at("gains_mean_sd").items()) {
      means.push_back(row.at(field).at(0).get<double>());
      sds.push_back(row.at(field).at(1).get<double>());
    }
    ASSERT_EQ(means.size(), 5u);
    double m = 0.0;
    for (double x : means) m += x / 5.0;
    double variance = 0.0;
    for (std::size_t i = 0; i < 5; ++i)
      variance += (sds[i] * sds[i] + (means[i] - m) * (means[i] - m)) / 5.0;
    EXPECT_NEAR(mean.gains.*member, m, 1e-12 * std::abs(m)) << field;
    EXPECT_NEAR(sd.*member, std::sqrt(variance), 1e-12 * std::sqrt(variance)) << field;
    EXPECT_NEAR(below.gains.*member, m - std::sqrt(variance), 1e-12 * std::abs(m)) << field;
    EXPECT_NEAR(above.gains.*member, m + std::sqrt(variance), 1e-12 * std::abs(m)) << field;
  }
  // kb2, by hand: the means 1.24, 1.13, 1.62, 1.07, 1.605 average 1.333.
  EXPECT_DOUBLE_EQ(mean.gains.kb2, 1.333);
  // Delays at the mean of Table II (146, 46, 176, 134 ms) in all three sets.
  for (const PdRider* set : {&mean, &below, &above}) {
    EXPECT_EQ(set->delays.tau1, 0.146);
    EXPECT_EQ(set->delays.tau2, 0.046);
    EXPECT_EQ(set->delays.tau3, 0.176);
    EXPECT_EQ(set->delays.tau4, 0.134);
  }
  for (const RiderSubject set :
       {RiderSubject::mean, RiderSubject::mean_minus_sd, RiderSubject::mean_plus_sd}) {
    EXPECT_EQ(matching_subject(wang_yi_liu_subject(set)), set);
    EXPECT_EQ(parse_rider_subject(to_string(set)), set);
  }
}

// The feedback paths are [W]'s two laws, written out by hand on phi_b = phi1, phi_h = phi2 - phi1.
TEST(PdRider, FeedbackPathsAreWangYiLiusLawsOnOurState) {
  const PdRider rider = wang_yi_liu_subject(RiderSubject::C);
  const double v = 2.1;
  const auto terms = pd_feedback_terms(rider, v);
  // A different state at each delay, as the delay lines would hold.
  const Eigen::Matrix<double, 6, 1> at[5] = {
      (Eigen::Matrix<double, 6, 1>() << 0.1, 0.02, 0.05, 0.3, -0.1, 0.2).finished(),
      (Eigen::Matrix<double, 6, 1>() << -0.2, 0.03, -0.01, 0.1, 0.4, -0.3).finished(),
      (Eigen::Matrix<double, 6, 1>() << 0.0, -0.04, 0.02, -0.2, 0.25, 0.15).finished(),
      (Eigen::Matrix<double, 6, 1>() << 0.3, 0.06, 0.01, 0.0, -0.05, 0.1).finished(),
      (Eigen::Matrix<double, 6, 1>() << 0.1, -0.02, 0.07, 0.2, 0.35, -0.45).finished()};
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (int i = 0; i < 5; ++i) u += terms[i].gain * at[i];
  auto phi_b = [](const auto& x) { return x(1); };
  auto phi_h = [](const auto& x) { return x(2) - x(1); };
  auto phi_b_rate = [](const auto& x) { return x(4); };
  auto phi_h_rate = [](const auto& x) { return x(5) - x(4); };
  const PdRiderGains& k = rider.gains;
  const double delta = (k.kb1 * phi_b(at[3]) + k.kb2 * phi_b_rate(at[4]) + k.kb3 * phi_h(at[3]) +
                        k.kb4 * phi_h_rate(at[4])) /
                       (v * v);
  const double hip = k.kh0 * phi_h(at[0]) + k.kh1 * phi_b(at[1]) + k.kh2 * phi_b_rate(at[2]) +
                     k.kh3 * phi_h(at[1]) + k.kh4 * phi_h_rate(at[2]);
  EXPECT_NEAR(u(0), delta, 1e-15);
  EXPECT_NEAR(u(1), hip, 1e-12);
  const double delays[5] = {0.0, rider.delays.tau1, rider.delays.tau2, rider.delays.tau3,
                            rider.delays.tau4};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(terms[i].delay, delays[i]);
}

TEST(PdRider, RefusesTheBdpAndNamesTheFieldOfABadGainOrDelay) {
  PointSpec spec = rider_point();
  spec.model.kind = ModelKind::bdp;
  std::vector<FieldError> errors = validate(spec);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "controller");
  spec = rider_point();
  spec.controller.pd_rider().rider.delays.tau3 = 2.5;
  spec.controller.pd_rider().rider.gains.kb2 = std::nan("");
  errors = validate(spec);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].field, "kb2");
  EXPECT_EQ(errors[1].field, "tau3");
  EXPECT_EQ(errors[1].message, "tau3 = 2.5: must be in [0, 2]");
}

// The sampled loop of the trial tends to [W]'s continuous loop as h -> 0: the growth rate of
// the discrete loop, log(rho) / h, approaches the rightmost root's real part, with an error
// proportional to h (the zero-order hold adds about h/2 of delay). Delays on a 20 ms grid, so
// that every h here holds them exactly.
TEST(PdRider, SampledLoopTendsToTheContinuousLoopAsTheIntervalShrinks) {
  PointSpec spec = rider_point();
  spec.controller.pd_rider().rider.gains.kb2 = 5.0;  // inside the stable region of our SDP
  spec.controller.pd_rider().rider.delays = {0.16, 0.06, 0.2, 0.16};
  const CharacteristicRoots continuous = pd_rider_continuous_stability(spec);
  EXPECT_LT(continuous.residual, 1e-12);
  ASSERT_TRUE(continuous.stable);
  std::vector<double> error_per_h;
  for (double dt : {0.005, 0.002, 0.001}) {
    spec.trial.dt = dt;
    const DiscreteStability sampled = discrete_stability(spec);
    const double rate = std::log(sampled.spectral_radius) / sampled.control_interval;
    error_per_h.push_back((rate - continuous.spectral_abscissa) / sampled.control_interval);
  }
  // First order: the same error per unit h at h = 10, 4 and 2 ms (19 s^-2 here).
  EXPECT_GT(error_per_h.back(), 0.0);
  for (double e : error_per_h) EXPECT_NEAR(e, error_per_h.back(), 0.05 * error_per_h.back());
  // More collocation nodes move the rightmost root by nothing that matters.
  const CharacteristicRoots fine = rightmost_roots(pd_rider_delay_equation(spec), 60);
  EXPECT_NEAR(fine.spectral_abscissa, continuous.spectral_abscissa, 1e-9);
}

// With no delays and no hip control the upper body falls about the hip: the continuous
// loop's rightmost root is then the unstable root of the 4x4 lean dynamics alone.
TEST(PdRider, UndelayedContinuousLoopIsItsOdeEigenvalues) {
  PointSpec spec = rider_point();
  spec.controller.pd_rider().rider.delays = {0.0, 0.0, 0.0, 0.0};
  const PdRiderLinearModel model = pd_rider_linear_model(spec);
  Eigen::Matrix4d closed = model.A;
  for (const auto& gain : model.gains) closed += model.B * gain;
  const double abscissa =
      Eigen::EigenSolver<Eigen::Matrix4d>(closed).eigenvalues().real().maxCoeff();
  EXPECT_NEAR(pd_rider_continuous_stability(spec).spectral_abscissa, abscissa, 1e-10);
}

// A practically noise-free trial from a small lean follows the linear sampled loop's iterates:
// this ties the loop matrix to the trial code (timing of the delays, imposed steering).
TEST(PdRider, LoopMatrixIteratesReproduceTheNoiseFreeTrial) {
  PointSpec spec = rider_point(RiderSubject::D);
  spec.controller.pd_rider().rider.gains.kb2 = 5.0;
  spec.controller.noise = NoiseAmplitudes::uniform(1e-20);
  spec.trial.duration = 3.0;
  spec.trial.integrator = IntegratorKind::rk4;
  spec.trial.rk4_substeps = 20;
  const double lean = 1e-5;  // small enough for the nonlinear SDP to be linear to ~1e-10
  spec.trial.initial_lean = lean;
  std::vector<TraceSample> trace;
  run_trial_traced(prepare_point(spec), {1, 0, 0}, trace);
  const Eigen::MatrixXd loop = pd_rider_discrete_loop(spec);
  // The delay lines hold the signals of the initial state (the sensors' history before t = 0).
  const PdRiderLinearModel model = pd_rider_linear_model(spec);
  const Eigen::Vector4d x0(lean, 0.0, 0.0, 0.0);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(loop.rows());
  s.head<4>() = x0;
  Eigen::Index offset = 4;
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
    scale = std::max(scale, s.head<4>().cwiseAbs().maxCoeff());
  }
  EXPECT_GT(scale, lean);
  EXPECT_LT(worst, 1e-4 * scale) << "scale " << scale;
}

// Both sides of a boundary in kb2, found by the sampled analysis, against 200 s noise-free
// nonlinear trials started at phi1 = 0.01 rad.
TEST(PdRider, LinearStabilityAgreesWithLongNoiseFreeTrialsAcrossTheBoundary) {
  PointSpec spec = rider_point();
  spec.trial.dt = 0.005;
  auto radius = [&](double kb2) {
    PointSpec at = spec;
    at.controller.pd_rider().rider.gains.kb2 = kb2;
    return discrete_stability(at).spectral_radius;
  };
  // The published kb2 = 1.24 is unstable on our SDP; 5 is stable: bisect between them.
  double low = 1.24, high = 5.0;
  ASSERT_GT(radius(low), 1.0);
  ASSERT_LT(radius(high), 1.0);
  while (high - low > 1e-3) {
    const double mid = 0.5 * (low + high);
    (radius(mid) < 1.0 ? high : low) = mid;
  }
  auto quiet_trial = [&](double kb2) {
    PointSpec at = spec;
    at.controller.pd_rider().rider.gains.kb2 = kb2;
    at.controller.noise = NoiseAmplitudes::uniform(1e-12);
    at.trial.duration = 200;
    at.trial.integrator = IntegratorKind::rk4;
    at.trial.initial_lean = 0.01;
    std::vector<TraceSample> trace;
    const TrialResult result = run_trial_traced(prepare_point(at), {1, 0, 0}, trace);
    double early = 0.0, late = 0.0;
    for (std::size_t k = 0; k < trace.size(); ++k) {
      const double size = std::abs(trace[k].state(1));
      if (k >= 1000 && k < 2000) early = std::max(early, size);
      if (k + 2000 >= trace.size()) late = std::max(late, size);
    }
    return std::tuple{result.skid, early, late};
  };
  const double margin = 0.3;
  SCOPED_TRACE("boundary kb2 = " + std::to_string(high));
  const auto [stable_skid, stable_early, stable_late] = quiet_trial(high + margin);
  EXPECT_FALSE(stable_skid);
  EXPECT_LT(stable_late, std::max(0.5 * stable_early, 1e-6));
  const auto [unstable_skid, unstable_early, unstable_late] = quiet_trial(low - margin);
  EXPECT_TRUE(unstable_skid || unstable_late > 2 * unstable_early);
}

}  // namespace
}  // namespace bikeofc::core
