#pragma once
// The sampled loop of [W]'s PD rider on a linearised plant with the steering angle imposed
// (MODEL.md sections 5 and 7), whichever the plant: its one-interval map and the rider's
// delayed feedback paths give the loop matrix with its delay lines.

#include <Eigen/Core>
#include <array>

namespace bikeofc::core {

/// The plant over one control interval: s_{k+1} = Phi s_k + Gamma [steering command, hip
/// torque]_k, with s_k the lean state X_k (rows 0-3) followed by any states the plant needs
/// (the bikebot's current steering angle).
struct PdSampledPlant {
  Eigen::MatrixXd Phi;
  Eigen::MatrixXd Gamma;  // Phi.rows() x 2
};

/// The loop that run_trial simulates, linearised and noise-free: the rider's laws evaluated
/// every h on measurements n_i = round(tau_i / h) intervals old. State: s_k, then for each
/// feedback path with n_i > 0 and each input it drives (in pd_feedback_terms order, steering
/// before hip), the scalar signal c X of that path at ages 1..n_i (c the path's gain row on
/// the lean state X).
Eigen::MatrixXd pd_sampled_loop(const PdSampledPlant& plant,
                                const std::array<Eigen::Matrix<double, 2, 4>, 5>& gains,
                                const std::array<double, 5>& delays, double h);

}  // namespace bikeofc::core
