#pragma once
// The discrete closed loop of run_trial's OFC (MODEL.md section 5), linearised and noise-free,
// with its delay lines: one finite linear system whose spectral radius says whether the
// delayed loop is stable.

#include <Eigen/Core>

#include "bikeofc/core/lqg_design.hpp"
#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::core {

/// The augmented state s_k at the start of control interval k, in this order:
///   x_k (6, the plant), xhat (6, the estimator state after interval k-1),
///   y_{k-1}, ..., y_{k-n_s} (6 n_s, measurements on their way to the estimator),
///   u_{k-1}, ..., u_{k-n_c} (2 n_c, issued commands: in flight or needed by the predictor),
/// with n_c = max(n_m, 1) for naive OFC and n_s + n_m + 1 for predictive OFC. The plant is
/// the linearisation of the simulated plant at its own speed, discretised over h (ZOH); the
/// controller is the design of `design` (internal model at the model speed).
struct DelayedLoop {
  Eigen::MatrixXd matrix;  // s_{k+1} = matrix s_k
  int motor_intervals;     // n_m = delay_intervals(motor_delay, h)
  int sensory_intervals;   // n_s
  int command_slots;       // n_c
};

/// The exact one-interval map of the implemented loop (the controller step of trial.cpp,
/// ofc_controller_step.hpp, with noise removed and the plant linearised), built column by
/// column from that map.
/// @throws std::invalid_argument if validate(spec) fails.
DelayedLoop delayed_closed_loop(const PointSpec& spec, const LqgDesign& design);

}  // namespace bikeofc::core
