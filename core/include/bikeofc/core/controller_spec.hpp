#pragma once
// The computational system of [M] (MODEL.md section 3): noise, what the controller has
// learned about it, its internal model's speed, and its cost.

namespace bikeofc::core {

/// MODEL.md section 6 item 3: predictor form (as [M] prints the update) or current form.
enum class KalmanForm { predictor, current };
/// MODEL.md section 6 item 4: noise scaled as [M] writes it ("paper") or as the discrete
/// equivalent of continuous white noise ("white").
enum class NoiseModel { paper, white };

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
  double steer = 0.001;       // w_delta
  double upper_body = 1.0;    // w_phi2
  double cog_lower = 0.821;   // weight of phi1 in the combined CoG lean angle
  double cog_upper = 0.179;   // weight of phi2
  double effort_steer = 1.0;
  double effort_hip = 1.0;
};

struct ControllerSpec {
  NoiseAmplitudes noise;
  double motor_fraction = 1.0;   // f of the learned motor covariance Sigma_h
  double sensor_fraction = 1.0;  // f of the learned sensor covariance Psi_h
  double speed_fraction = 1.0;   // internal model speed / plant speed
  CostWeights cost;
  KalmanForm kalman_form = KalmanForm::predictor;
  NoiseModel noise_model = NoiseModel::paper;
  double motor_delay = 0.0;    // [s]; MODEL.md section 5 (not honoured yet: must be 0)
  double sensory_delay = 0.0;  // [s]; as above
};

const char* to_string(KalmanForm form);
const char* to_string(NoiseModel model);

}  // namespace bikeofc::core
