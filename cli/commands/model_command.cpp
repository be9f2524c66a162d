// `bikeofc model`: the internal model, its discretisation and the LQG gains at one point.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "bikeofc/core/lqg_design.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "point_options.hpp"

namespace bikeofc::cli {
namespace {

std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::MatrixXd& matrix) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(matrix, false);
  std::vector<std::complex<double>> values(solver.eigenvalues().begin(),
                                           solver.eigenvalues().end());
  std::sort(values.begin(), values.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return values;
}

nlohmann::json rows(const Eigen::MatrixXd& matrix) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) row.push_back(matrix(i, j));
    out.push_back(row);
  }
  return out;
}

nlohmann::json pairs(const std::vector<std::complex<double>>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& value : values) out.push_back({value.real(), value.imag()});
  return out;
}

void print_matrix(const char* title, const Eigen::MatrixXd& matrix) {
  const Eigen::IOFormat format(6, 0, "  ", "\n", "  [", "]");
  std::cout << title << "\n" << matrix.format(format) << "\n\n";
}

void print_eigenvalues(const char* title, const std::vector<std::complex<double>>& values) {
  std::cout << title << "\n";
  for (const auto& value : values) {
    std::cout << "  " << std::setw(14) << value.real() << (value.imag() < 0 ? " - " : " + ")
              << std::setw(12) << std::abs(value.imag()) << "i   |.| = " << std::abs(value) << "\n";
  }
  std::cout << "\n";
}

void run(const PointOptions& options, bool json) {
  const core::PointSpec spec = resolve_point(options);
  if (spec.controller.kind() != core::ControllerKind::ofc)
    throw UsageError("--controller " + std::string(core::to_string(spec.controller.kind())) +
                     ": bikeofc model shows the OFC's internal model and LQG design, which "
                     "only --controller ofc has");
  const core::LqgDesign d = core::design_lqg(spec);
  const Eigen::MatrixXd closed_loop = d.Ah - d.Bh * d.lqr_gain;
  const Eigen::MatrixXd estimator = d.Ah - d.kalman_gain;  // C = I
  const auto open_loop_values = sorted_eigenvalues(d.A);
  const auto closed_loop_values = sorted_eigenvalues(closed_loop);
  const auto estimator_values = sorted_eigenvalues(estimator);
  if (json) {
    nlohmann::json out{
        {"model", core::to_string(spec.model.kind)},
        {"speed", spec.model.speed},
        {"model_speed", spec.model.speed * spec.controller.speed_fraction},
        {"control_interval", spec.trial.control_interval()},
        {"A", rows(d.A)},
        {"B", rows(d.B)},
        {"Ah", rows(d.Ah)},
        {"Bh", rows(d.Bh)},
        {"lqr_gain", rows(d.lqr_gain)},
        {"kalman_gain", rows(d.kalman_gain)},
        {"open_loop_eigenvalues", pairs(open_loop_values)},
        {"closed_loop_eigenvalues", pairs(closed_loop_values)},
        {"estimator_eigenvalues", pairs(estimator_values)},
        {"eigenvalue_note",
         "open loop: continuous A; closed loop and estimator: discrete, per control interval"},
        {"lqr_dare_residual", d.lqr_residual},
        {"kalman_dare_residual", d.kalman_residual},
    };
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << "model " << core::to_string(spec.model.kind) << ", plant speed " << spec.model.speed
            << " m/s, internal model speed " << spec.model.speed * spec.controller.speed_fraction
            << " m/s, h = " << spec.trial.control_interval() << " s, damping "
            << core::to_string(spec.model.joints.damping) << ", hip torque "
            << core::to_string(spec.model.hip_torque) << "\n\n";
  print_matrix("A (continuous internal model, x = [delta, phi1, phi2, rates])", d.A);
  print_matrix("B", d.B);
  print_matrix("A_h = expm(A h)", d.Ah);
  print_matrix("B_h", d.Bh);
  print_matrix("LQR gain M (u = -M xhat)", d.lqr_gain);
  print_matrix(spec.controller.ofc().kalman_form == core::KalmanForm::predictor
                   ? "Kalman gain L (predictor form)"
                   : "Kalman gain (current form)",
               d.kalman_gain);
  print_eigenvalues("Open-loop eigenvalues of A [1/s]", open_loop_values);
  print_eigenvalues("Closed-loop eigenvalues of A_h - B_h M (per interval)", closed_loop_values);
  print_eigenvalues("Estimator eigenvalues of A_h - L C (per interval)", estimator_values);
  std::cout << "DARE relative residuals: LQR " << d.lqr_residual << ", Kalman " << d.kalman_residual
            << "\n";
}

}  // namespace

void register_model_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "model",
      "Print the internal model, its discretisation, the LQR and Kalman gains and eigenvalues");
  auto options = std::make_shared<PointOptions>();
  auto format = std::make_shared<std::string>("text");
  add_point_options(*command, *options);
  add_format_option(*command, *format, {"text"}, "one object");
  command->callback([options, format] { run(*options, is_json_format(*format)); });
}

}  // namespace bikeofc::cli
