#pragma once
// One control interval of [M]'s OFC (MODEL.md sections 3-5): the estimator update, the
// prediction over the delays (predictive OFC) and the LQR command. The one place that says
// what the controller does: the trial (trial.cpp) runs it on noisy data, the loop matrix of
// the stability analysis (ofc_loop_matrix.cpp) on the unit vectors of its augmented state,
// so the analysed loop is the simulated one.

#include "bikeofc/core/controller_spec.hpp"
#include "bikeofc/core/lqg_design.hpp"

namespace bikeofc::core {

/// The OFC's timing in whole control intervals (docs/DELAYS-DERIVATION.md). Every reading
/// runs xhat_k = A_h xhat_{k-1} + B_h u_{k-a} + L (y_{k-n_s} - xhat_{k-1}) (predictor form)
/// and then predicts over H intervals with the stored commands; the readings differ in a and
/// H only (T = n_s + n_m; DELAYS-DERIVATION section 4c's table):
///   naive                        a = 1,     H = 0
///   predictive                   a = T,     H = T - 1   (current form: a = T + 1, H = T)
///   predictive_printed           a = 1,     H = T - 1   (current form: a = 1,     H = T)
///   predictive_from_measurement  a = T + 1, H = T       (both forms)
/// At T = 0 every reading is a = 1, H = 0: [M]'s undelayed loop.
struct OfcTiming {
  int motor;        // n_m = delay_intervals(motor_delay, h)
  int sensory;      // n_s
  bool predictor;   // KalmanForm::predictor
  bool predictive;  // any DelayCompensation but naive
  // H: the intervals over which predictive OFC carries its estimate forward to t + d_m (0 for
  // naive OFC), from t - d_s + h (predictive in the predictor form: xhat is the one-step
  // prediction of x at t - d_s + h) or from t - d_s (the current form; and
  // predictive_from_measurement, which reads xhat as the estimate of x at t - d_s).
  int horizon;
  // a: the age of the command the estimator update applies, u_{k-a}. Naive OFC: 1, [M]'s
  // u_prev. Predictive OFC: the command the plant actually received over the interval the
  // update steps across, H + 1 (u_{k-T} in the predictor form, u_{k-T-1} in the current form
  // and for predictive_from_measurement). With no delay the predictor form of predictive
  // would need u_k itself, not yet computed, and predictive OFC is [M]'s loop unchanged.
  // Printed-update predictive OFC: always 1, [M]'s u_prev, though the update steps across the
  // interval at t - d_s (DELAYS-DERIVATION section 4a).
  int model_input_age;
};

inline OfcTiming ofc_timing(const OfcController& ofc, double control_interval) {
  OfcTiming t{};
  t.motor = delay_intervals(ofc.motor_delay, control_interval);
  t.sensory = delay_intervals(ofc.sensory_delay, control_interval);
  t.predictor = ofc.kalman_form == KalmanForm::predictor;
  t.predictive = ofc.delay_compensation != DelayCompensation::naive;
  const bool printed_update = ofc.delay_compensation == DelayCompensation::predictive_printed;
  const bool from_measurement =
      ofc.delay_compensation == DelayCompensation::predictive_from_measurement;
  const int total = t.sensory + t.motor;
  t.horizon = !t.predictive || total == 0        ? 0
              : t.predictor && !from_measurement ? total - 1
                                                 : total;
  t.model_input_age = t.predictive && total > 0 && !printed_update ? t.horizon + 1 : 1;
  return t;
}

/// One interval: updates `xhat` with the measurement `y` (the one from d_s earlier), sets
/// `estimate` to the state the LQR gain is applied to (xhat carried forward to t + d_m by
/// predictive OFC) and returns the command u = -K estimate. `command(age)` is u_{k-age}, the
/// command issued `age` intervals ago (1 <= age <= T + 1).
template <typename Vector, typename CommandAgo>
Eigen::Vector2d ofc_controller_step(const LqgDesign& d, const OfcTiming& timing, Vector& xhat,
                                    const Vector& y, const CommandAgo& command, Vector& estimate) {
  const Eigen::Vector2d model_input = command(timing.model_input_age);
  if (timing.predictor) {
    // As [M] prints the update: xhat <- Ah xhat + Bh u_prev + L (y - C xhat), C = I.
    xhat = d.Ah * xhat + d.Bh * model_input + d.kalman_gain * (y - xhat);
  } else {
    const Vector predicted = d.Ah * xhat + d.Bh * model_input;
    xhat = predicted + d.kalman_gain * (y - predicted);
  }
  estimate = xhat;
  for (int age = timing.horizon; age >= 1; --age) estimate = d.Ah * estimate + d.Bh * command(age);
  return -d.lqr_gain * estimate;
}

}  // namespace bikeofc::core
