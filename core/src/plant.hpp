#pragma once
// What the plants of a trial (lane_plants.hpp: x' = f(x, z), the path curvature and the combined
// CoG lean angle, one trial per lane) compute from, once per point: the models' constants.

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

/// The SDP's constants at the point's speed.
class SdpPlant {
 public:
  explicit SdpPlant(const ModelSpec& model) : constants_(sdp_constants(model, model.speed)) {}
  const SdpConstants& constants() const { return constants_; }

 private:
  SdpConstants constants_;
};

/// The bikebot's x' = f(x, z) with the steering imposed, on any state and input indexed by []
/// and any lane type (lanes.hpp).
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

/// The constants of [W]'s rider-bikebot (MODEL.md section 7) with the steering angle imposed
/// (BikebotImposedSteerLanes), in the trial's
/// state x = [delta, phi_b, phi_b + phi_h, delta', phi_b', phi_b' + phi_h'] (x(2) the upper
/// body's absolute roll, as phi2 of the SDP; the rider's phi_h = x(2) - x(1)). The plant sees
/// the steering rate (through the yaw acceleration, [W] (2)), so a step in delta would be an
/// impulse: the imposed steering instead moves at the constant rate x(3) over an interval,
/// from the angle at its start to the angle commanded, which it reaches at the interval's end
/// (delta'' = 0 within). z = [unused, u_h]: the steering is in the state.
class BikebotImposedSteerPlant {
 public:
  explicit BikebotImposedSteerPlant(const ModelSpec& model)
      : constants_(bikebot_constants(model)), cog_(bikebot_combined_cog(constants_)) {}
  const BikebotConstants& constants() const { return constants_; }
  const CombinedCog& cog() const { return cog_; }

 private:
  BikebotConstants constants_;
  CombinedCog cog_;
};

/// The BDP's linear plant x' = A x + B z at the point's speed, and its outputs' geometry.
class BdpPlant {
 public:
  explicit BdpPlant(const ModelSpec& model);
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
