// [W]'s PD rider on the bikebot linearised (bikebot_rider_linearisation.hpp; MODEL.md
// section 7).

#include "bikeofc/core/bikebot_rider_linearisation.hpp"

#include <Eigen/LU>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "bikebot_model.hpp"
#include "bikeofc/core/check.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "pd_sampled_loop.hpp"

namespace bikeofc::core {

BikebotRiderLinearModel bikebot_rider_linear_model(const PointSpec& spec) {
  throw_if_invalid(spec);
  BIKEOFC_CHECK(spec.controller.kind() == ControllerKind::pd_delay,
                "bikebot_rider_linear_model: the point's controller is not pd_delay");
  BIKEOFC_CHECK(spec.model.kind == ModelKind::bikebot,
                "bikebot_rider_linear_model: the point's model is not the bikebot");
  const BikebotJacobian jacobian =
      bikebot_jacobian(bikebot_constants(spec.model), BikebotState::Zero(), BikebotInput::Zero());
  // [W]'s q = (phi_b, phi_h, phi_b', phi_h') = T X with phi_h = X(1) - X(0).
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(1, 0) = -1.0;
  T(3, 2) = -1.0;
  Eigen::Matrix4d T_inverse = Eigen::Matrix4d::Identity();
  T_inverse(1, 0) = 1.0;
  T_inverse(3, 2) = 1.0;
  BikebotRiderLinearModel out;
  out.A = T_inverse * jacobian.A * T;
  out.B = T_inverse * jacobian.B;
  const auto terms = pd_feedback_terms(spec.controller.pd_rider().delayed_rider(),
                                       spec.controller.speed_fraction * spec.model.speed);
  constexpr std::array<int, 4> lean{1, 2, 4, 5};
  for (std::size_t t = 0; t < terms.size(); ++t) {
    for (int j = 0; j < 4; ++j) out.gains[t].col(j) = terms[t].gain.col(lean[j]);
    out.delays[t] = terms[t].delay;
  }
  return out;
}

Eigen::MatrixXd bikebot_rider_discrete_loop(const PointSpec& spec) {
  const BikebotRiderLinearModel model = bikebot_rider_linear_model(spec);
  const double h = spec.trial.control_interval();
  // (X, delta, r, u_h)' = F (X, delta, r, u_h) with delta' = r, r and u_h held.
  Eigen::Matrix<double, 7, 7> F = Eigen::Matrix<double, 7, 7>::Zero();
  F.topLeftCorner<4, 4>() = model.A;
  F.block<4, 3>(0, 4) = model.B;
  F(4, 5) = 1.0;
  const Eigen::Matrix<double, 7, 7> E = (F * h).exp();
  // r = (command - delta_k) / h: delta_{k+1} = the command.
  PdSampledPlant plant{Eigen::MatrixXd::Zero(5, 5), Eigen::MatrixXd::Zero(5, 2)};
  plant.Phi.topLeftCorner(4, 4) = E.topLeftCorner<4, 4>();
  plant.Phi.block(0, 4, 4, 1) = E.block<4, 1>(0, 4) - E.block<4, 1>(0, 5) / h;
  plant.Gamma.block(0, 0, 4, 1) = E.block<4, 1>(0, 5) / h;
  plant.Gamma.block(0, 1, 4, 1) = E.block<4, 1>(0, 6);
  plant.Gamma(4, 0) = 1.0;
  return pd_sampled_loop(plant, model.gains, model.delays, h);
}

DelayEquation bikebot_rider_delay_equation(const PointSpec& spec) {
  const BikebotRiderLinearModel model = bikebot_rider_linear_model(spec);
  const Eigen::Vector4d angle = model.B.col(0), rate = model.B.col(1), hip = model.B.col(2);
  // The instantaneous paths' X'(t) terms: M X'(t) = ..., M = I - b_rate g_rate(0).
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  DelayEquation equation;
  equation.A0 = model.A;
  struct Path {
    Eigen::Matrix4d retarded, neutral;
    double delay;
  };
  std::vector<Path> paths;
  for (std::size_t t = 0; t < model.delays.size(); ++t) {
    const Eigen::Matrix<double, 1, 4> steer = model.gains[t].row(0);
    // g X'(t - tau) = g_angles (X(2), X(3))(t - tau) + g_rates X'(t - tau).
    Eigen::Matrix<double, 1, 4> angles_as_rates = Eigen::Matrix<double, 1, 4>::Zero();
    angles_as_rates.tail<2>() = steer.head<2>();
    Eigen::Matrix<double, 1, 4> rates = steer;
    rates.head<2>().setZero();
    const Path path{angle * steer + hip * model.gains[t].row(1) + rate * angles_as_rates,
                    -rate * rates, model.delays[t]};
    if (path.delay > 0.0) {
      paths.push_back(path);
    } else {
      equation.A0 += path.retarded;
      M += path.neutral;
    }
  }
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(M);
  if (!lu.isInvertible())
    throw std::invalid_argument(
        "the undelayed steering-rate gains make the loop's acceleration singular");
  equation.A0 = lu.solve(equation.A0);
  for (const Path& path : paths) {
    if (!path.retarded.isZero(0.0)) equation.terms.push_back({lu.solve(path.retarded), path.delay});
    if (!path.neutral.isZero(0.0)) equation.neutral.push_back({lu.solve(path.neutral), path.delay});
  }
  return equation;
}

}  // namespace bikeofc::core
