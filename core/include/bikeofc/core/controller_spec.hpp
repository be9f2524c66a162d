#pragma once
// The computational system of [M] (MODEL.md section 3): noise, what the controller has
// learned about it, its internal model's speed, and its cost.

#include <variant>

#include "bikeofc/core/pd_rider.hpp"

namespace bikeofc::core {

/// What balances the bicycle: [M]'s stochastic optimal feedback control (LQR gain on a
/// Kalman estimate, sections 3-4) or [W]'s delayed PD rider (section 5; SDP only).
enum class ControllerKind { ofc, pd_delay };

/// MODEL.md section 6 item 3: predictor form (as [M] prints the update) or current form.
enum class KalmanForm { predictor, current };
/// MODEL.md section 6 item 4: noise scaled as [M] writes it ("paper") or as the discrete
/// equivalent of continuous white noise ("white").
enum class NoiseModel { paper, white };
/// MODEL.md section 5: how the controller treats the sensorimotor delays. `naive`: the loop
/// of section 4 fed with the delayed measurement (its plant receives the delayed command);
/// `predictive`: the estimator estimates the state at t - d_s and predicts it forward over
/// d_s + d_m intervals with the efference copies of the commands in flight, then applies
/// the LQR gain (docs/DELAYS-DERIVATION.md). `predictive_printed`: the same prediction, but the
/// estimator keeps [M]'s printed update, fed the controller's own command of one interval
/// before rather than the one the plant received over the interval the update steps across
/// (DELAYS-DERIVATION section 4a). `predictive_from_measurement`: [M]'s printed update read
/// under the plant timing of [M]'s Fig 4, the estimate being that of the state at the
/// measurement's instant t - d_s: the update is fed the command the plant received over the
/// interval ending there and the prediction spans all d_s + d_m (DELAYS-DERIVATION section 4b).
/// All four are identical when both delays are zero.
enum class DelayCompensation { naive, predictive, predictive_printed, predictive_from_measurement };

/// Noise amplitudes: Phi = diag(steer, hip) for the motor noise, Xi = sensor * I6.
struct NoiseAmplitudes {
  double steer = 0.015;   // c_delta
  double hip = 0.015;     // c_phi2
  double sensor = 0.015;  // c_y
  static NoiseAmplitudes uniform(double c) { return {c, c, c}; }
};

/// Q = blockdiag(Qa, Qa), Qa = diag(steer, [[a^2, a b], [a b, b^2 + upper_body]]) with
/// a = cog_lower, b = cog_upper; R = diag(effort_steer, effort_hip).
struct CostWeights {
  double steer = 0.001;      // w_delta
  double upper_body = 1.0;   // w_phi2
  double cog_lower = 0.821;  // weight of phi1 in the combined CoG lean angle
  double cog_upper = 0.179;  // weight of phi2
  double effort_steer = 1.0;
  double effort_hip = 1.0;
};

/// [M]'s stochastic optimal feedback control: what it learned about the noise, its cost, and
/// how it treats the sensorimotor delays (MODEL.md sections 3-5).
struct OfcController {
  double motor_fraction = 1.0;   // f of the learned motor covariance Sigma_h
  double sensor_fraction = 1.0;  // f of the learned sensor covariance Psi_h
  CostWeights cost;
  KalmanForm kalman_form = KalmanForm::predictor;
  // MODEL.md section 5. Rounded to the nearest whole number of control intervals h = 2 dt
  // (delay_intervals()); at most 2 s and at most max_delay_intervals intervals (validate()).
  double motor_delay = 0.0;    // [s] d_m: the plant receives the command issued d_m earlier
  double sensory_delay = 0.0;  // [s] d_s: the estimator receives the measurement from d_s earlier
  DelayCompensation delay_compensation = DelayCompensation::naive;
};

/// [W]'s delayed PD rider (MODEL.md section 5): its gains and delays (delays rounded to whole
/// control intervals as the OFC's), subject A by default.
struct PdRiderController {
  PdRider rider = wang_yi_liu_subject(RiderSubject::A);
  // [W]'s added steering actuation delay tau_s [s]: the steering motor follows the handlebar
  // tau_s late, so both steering paths' delays are tau3 + tau_s and tau4 + tau_s (MODEL.md
  // section 5). The rider's own tau3, tau4 (and its subject) are unchanged.
  double steering_actuation_delay = 0.0;

  /// The rider as the loop sees it: tau3 and tau4 with the actuation delay added.
  PdRider delayed_rider() const {
    PdRider delayed = rider;
    delayed.delays.tau3 += steering_actuation_delay;
    delayed.delays.tau4 += steering_actuation_delay;
    return delayed;
  }
};

struct ControllerSpec {
  // What every controller has. The noise acts on the PD rider as on the OFC loop: sensor
  // noise on the fed-back signals, motor noise on the imposed steering angle [rad] and on the
  // hip torque, each N(0, h c) per interval (noise_model applies).
  NoiseAmplitudes noise;
  NoiseModel noise_model = NoiseModel::paper;
  // Internal model speed / plant speed; for the PD rider, the speed it divides its steering
  // gains by.
  double speed_fraction = 1.0;
  std::variant<OfcController, PdRiderController> law;

  ControllerKind kind() const {
    return std::holds_alternative<OfcController>(law) ? ControllerKind::ofc
                                                      : ControllerKind::pd_delay;
  }
  /// Replaces the law by `kind`'s defaults unless it already is one of `kind`.
  void set_kind(ControllerKind kind);
  /// The law, which must be of that kind (BIKEOFC_CHECK: asking for the other is a bug).
  OfcController& ofc();
  const OfcController& ofc() const;
  PdRiderController& pd_rider();
  const PdRiderController& pd_rider() const;
};

/// Capacity of the trial's delay lines, per delay: 2 s at the default h = 0.02 s.
inline constexpr int max_delay_intervals = 100;

/// A delay in seconds as whole control intervals: round(delay / h), halves away from zero
/// (std::lround). The delay actually simulated is delay_intervals(delay, h) * h.
int delay_intervals(double delay, double control_interval);

const char* to_string(ControllerKind kind);
const char* to_string(KalmanForm form);
const char* to_string(NoiseModel model);
const char* to_string(DelayCompensation compensation);

}  // namespace bikeofc::core
