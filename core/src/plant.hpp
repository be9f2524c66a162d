#pragma once
// The simulated plants of a trial, as concrete types (no virtual dispatch in the trial loop):
// each gives x' = f(x, z), the path curvature and the combined CoG lean angle.

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "balance_metric.hpp"
#include "bdp_model.hpp"
#include "bikebot_model.hpp"
#include "combined_cog.hpp"
#include "sdp_model.hpp"

namespace bikeofc::core {

using State = Eigen::Matrix<double, 6, 1>;
using Input = Eigen::Vector2d;

// Each plant also has a Cache: what f, the curvature and the lean angle of one state have in
// common (the SDP's trigonometric values), so that the trial loop computes it once per state.

class SdpPlant {
 public:
  using Cache = SdpTrig<double>;
  explicit SdpPlant(const ModelSpec& model) : constants_(sdp_constants(model, model.speed)) {}
  State derivative(const State& x, const Input& z) const {
    return sdp_derivative<double>(constants_, x, z);
  }
  Cache cache(const State& x) const { return sdp_trig<double>(constants_, x); }
  State derivative(const State& x, const Input& z, const Cache& cache) const {
    return sdp_derivative<double>(constants_, x, z, cache);
  }
  double curvature(const State& x) const { return sdp_curvature(constants_, x(0)); }
  double curvature(const State&, const Cache& cache) const {
    return sdp_curvature(constants_, cache);
  }
  double cog_lean(const State& x) const { return constants_.cog.lean(x(1), x(2)); }
  double cog_lean(const State&, const Cache& c) const {
    return constants_.cog.lean(c.sin1, c.cos1, c.sin2, c.cos2);
  }
  /// The cache of the same state with its steering angle set to `delta`: only the steering's
  /// two values change (the same calls as sdp_trig, so the same bits).
  void set_steering(Cache& c, double delta) const {
    c.tan_delta = lane_tan(delta);
    c.cos_slip = lane_cos(sdp_slip_angle(constants_, delta, c.tan_delta));
  }
  const SdpConstants& constants() const { return constants_; }

 private:
  SdpConstants constants_;
};

/// The SDP with its steering angle imposed ([W]'s rider, MODEL.md section 5): x(0) holds the
/// steering angle set by the controller for the interval, which the plant leaves unchanged
/// (delta' = delta'' = 0 over the interval); the lean equations see it through alpha(delta),
/// their only dependence on the steering. x(3) is not used by the dynamics; it keeps the
/// imposed steering's mean rate of change since the last interval for the record.
class SdpImposedSteerPlant {
 public:
  using Cache = SdpTrig<double>;
  explicit SdpImposedSteerPlant(const ModelSpec& model) : plant_(model) {}
  State derivative(const State& x, const Input& z, const Cache& cache) const {
    State rate = plant_.derivative(x, z, cache);
    rate(0) = 0.0;
    rate(3) = 0.0;
    return rate;
  }
  State derivative(const State& x, const Input& z) const { return derivative(x, z, cache(x)); }
  Cache cache(const State& x) const { return plant_.cache(x); }
  /// Imposes the steering angle `delta` for the next `interval` on x and its cache (two
  /// trigonometric calls, not six): a step.
  void impose_steering(State& x, Cache& c, double delta, double interval) const {
    x(3) = (delta - x(0)) / interval;
    x(0) = delta;
    plant_.set_steering(c, delta);
  }
  double curvature(const State& x, const Cache& c) const { return plant_.curvature(x, c); }
  double cog_lean(const State& x, const Cache& c) const { return plant_.cog_lean(x, c); }

 private:
  SdpPlant plant_;
};

/// BikebotImposedSteerPlant's x' = f(x, z) on any state and input indexed by [] and any lane
/// type (lanes.hpp): the same operations in the same order, so a lane of a batch computes the
/// double's bits.
template <typename V, typename StateVector, typename InputVector>
void bikebot_imposed_steer_rates(const BikebotConstants& c, const StateVector& x,
                                 const InputVector& z, StateVector& out) {
  const V cos_delta = lane_cos(V(x[0]));
  const std::array<V, 4> q{x[1], V(x[2] - x[1]), x[4], V(x[5] - x[4])};
  const std::array<V, 3> w{lane_tan(V(x[0])), V(x[3] / (cos_delta * cos_delta)), z[1]};
  std::array<V, 4> rate;
  bikebot_rates<V>(c, q, w, rate);
  out[0] = x[3];
  out[1] = x[4];
  out[2] = x[5];
  out[3] = V(0.0);
  out[4] = rate[2];
  out[5] = rate[2] + rate[3];
}

/// [W]'s rider-bikebot (MODEL.md section 7) with the steering angle imposed, in the trial's
/// state x = [delta, phi_b, phi_b + phi_h, delta', phi_b', phi_b' + phi_h'] (x(2) the upper
/// body's absolute roll, as phi2 of the SDP; the rider's phi_h = x(2) - x(1)). The plant sees
/// the steering rate (through the yaw acceleration, [W] (2)), so a step in delta would be an
/// impulse: the imposed steering instead moves at the constant rate x(3) over an interval,
/// from the angle at its start to the angle commanded, which it reaches at the interval's end
/// (delta'' = 0 within). z = [unused, u_h]: the steering is in the state.
class BikebotImposedSteerPlant {
 public:
  struct Cache {};  // the trigonometric values are the model's own
  explicit BikebotImposedSteerPlant(const ModelSpec& model)
      : constants_(bikebot_constants(model)), cog_(bikebot_combined_cog(constants_)) {}
  State derivative(const State& x, const Input& z) const {
    State out;
    bikebot_imposed_steer_rates<double>(constants_, x, z, out);
    return out;
  }
  State derivative(const State& x, const Input& z, const Cache&) const { return derivative(x, z); }
  Cache cache(const State&) const { return {}; }
  /// Sets the steering rate that takes delta from x(0) to `delta` over `interval`.
  void impose_steering(State& x, Cache&, double delta, double interval) const {
    x(3) = (delta - x(0)) / interval;
  }
  double curvature(const State& x, const Cache&) const {
    return bikebot_curvature(constants_, x(0), x(1));
  }
  double cog_lean(const State& x, const Cache&) const { return cog_.lean(x(1), x(2)); }
  /// [W]'s net balancing torque F of (11) at x (balance_metric.hpp): only this plant has one,
  /// so only its trials have a BM.
  double balance_torque(const State& x) const {
    return balance_torque_of_state<double>(constants_, x);
  }
  const BikebotConstants& constants() const { return constants_; }
  const CombinedCog& cog() const { return cog_; }

 private:
  BikebotConstants constants_;
  CombinedCog cog_;
};

class BdpPlant {
 public:
  struct Cache {};  // the linear plant shares nothing between f and the outputs
  explicit BdpPlant(const ModelSpec& model);
  State derivative(const State& x, const Input& z) const { return A_ * x + B_ * z; }
  Cache cache(const State&) const { return {}; }
  State derivative(const State& x, const Input& z, const Cache&) const { return derivative(x, z); }
  double curvature(const State& x) const { return bdp_curvature(model_, x(0), x(1)); }
  double curvature(const State& x, const Cache&) const { return curvature(x); }
  double cog_lean(const State& x) const { return cog_.lean(x(1), x(2)); }
  double cog_lean(const State& x, const Cache&) const { return cog_lean(x); }
  const Eigen::Matrix<double, 6, 6>& A() const { return A_; }
  const Eigen::Matrix<double, 6, 2>& B() const { return B_; }
  const ModelSpec& model() const { return model_; }
  const CombinedCog& cog() const { return cog_; }

 private:
  Eigen::Matrix<double, 6, 6> A_;
  Eigen::Matrix<double, 6, 2> B_;
  ModelSpec model_;
  CombinedCog cog_;
};

/// The combined CoG of the BDP: the benchmark's parts as the lower body, plus the upper body.
CombinedCog bdp_combined_cog(const BdpGeometry& geometry);

}  // namespace bikeofc::core
