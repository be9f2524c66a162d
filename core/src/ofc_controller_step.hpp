#pragma once
// One control interval of [M]'s OFC (MODEL.md sections 3-5): the estimator update, the
// prediction over the delays (predictive OFC) and the LQR command. The one place that says
// what the controller does: the trial (batched_trial_kernel.hpp) runs it on noisy data, one
// trial per lane, the loop matrix of the stability analysis (ofc_loop_matrix.cpp) at width 1
// on the unit vectors of its augmented state, so the analysed loop is the simulated one.

#include "bikeofc/core/controller_spec.hpp"
#include "bikeofc/core/lqg_design.hpp"
#include "lanes/lane_algebra.hpp"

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

/// The matrices of the OFC's step (LqgDesign), broadcast to the lanes.
template <typename V>
struct LaneLqg {
  explicit LaneLqg(const LqgDesign& d)
      : Ah(d.Ah), Bh(d.Bh), kalman_gain(d.kalman_gain), minus_lqr_gain(-d.lqr_gain) {}
  LaneMatrix<V, 6, 6> Ah;
  LaneMatrix<V, 6, 2> Bh;
  LaneMatrix<V, 6, 6> kalman_gain;
  // -K: the negation is exact, so (-K) e is Eigen's -K * e bit for bit.
  LaneMatrix<V, 2, 6> minus_lqr_gain;
};

/// One interval, one trial per lane: updates `xhat` with the measurement `y` (the one from d_s
/// earlier), sets `estimate` to the state the LQR gain is applied to (xhat carried forward to
/// t + d_m by predictive OFC) and returns the command u = -K estimate. `command(age)` is
/// u_{k-age}, the command issued `age` intervals ago (1 <= age <= T + 1). [M]'s printed update
/// (predictor form): xhat <- Ah xhat + Bh u_prev + L (y - C xhat), C = I.
template <typename V, typename CommandAgo>
LaneInput<V> ofc_controller_step(const LaneLqg<V>& d, const OfcTiming& timing, LaneState<V>& xhat,
                                 const LaneState<V>& y, const CommandAgo& command,
                                 LaneState<V>& estimate) {
  const LaneInput<V>& model_input = command(timing.model_input_age);
  const LaneState<V> free = lane_product(d.Ah, xhat);
  const LaneState<V> forced = lane_product(d.Bh, model_input);
  LaneState<V> innovation;
  if (timing.predictor) {
    for (int i = 0; i < 6; ++i) innovation[i] = y[i] - xhat[i];
    const LaneState<V> correction = lane_product(d.kalman_gain, innovation);
    for (int i = 0; i < 6; ++i) xhat[i] = free[i] + forced[i] + correction[i];
  } else {
    LaneState<V> predicted;
    for (int i = 0; i < 6; ++i) predicted[i] = free[i] + forced[i];
    for (int i = 0; i < 6; ++i) innovation[i] = y[i] - predicted[i];
    const LaneState<V> correction = lane_product(d.kalman_gain, innovation);
    for (int i = 0; i < 6; ++i) xhat[i] = predicted[i] + correction[i];
  }
  estimate = xhat;
  for (int age = timing.horizon; age >= 1; --age) {
    const LaneState<V> carried = lane_product(d.Ah, estimate);
    const LaneState<V> applied = lane_product(d.Bh, command(age));
    for (int i = 0; i < 6; ++i) estimate[i] = carried[i] + applied[i];
  }
  return lane_product(d.minus_lqr_gain, estimate);
}

}  // namespace bikeofc::core
