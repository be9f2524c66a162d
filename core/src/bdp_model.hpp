#pragma once
// The benchmark double pendulum (BDP) of [M] (MODEL.md section 2): the linear Meijaard
// benchmark bicycle with an upper body hinged at the hips, M q'' + C q' + K q = F z with
// q = [delta, phi1, phi2].

#include <Eigen/Core>

#include "bikeofc/core/model_spec.hpp"
#include "lanes/lane_math.hpp"

namespace bikeofc::core {

struct BdpMatrices {
  Eigen::Matrix3d M;
  Eigen::Matrix3d C;
  Eigen::Matrix3d K;
  Eigen::Matrix<double, 3, 2> F;  // input map of z = [T_delta, T_phi]
};

/// The second-order matrices at forward speed `speed`, joints and hip-torque form included.
BdpMatrices bdp_matrices(const ModelSpec& model, double speed);

/// The first-order form x' = A x + B z, x = [q, q'].
struct LinearStateSpace {
  Eigen::Matrix<double, 6, 6> A;
  Eigen::Matrix<double, 6, 2> B;
};
LinearStateSpace bdp_state_space(const ModelSpec& model, double speed);

/// Lower body (bicycle frames, wheels and the rider's lower body, as the benchmark's parts)
/// mass and CoG height, for the combined CoG lean angle.
struct BdpLowerBody {
  double mass;
  double cog_height;
};
BdpLowerBody bdp_lower_body(const BdpGeometry& geometry);

/// BDP curvature (MODEL.md section 2): tan(delta) cos(beta) / W * cos(lambda_tilt) / cos(phi1),
/// where [M]'s cos(pi/2 - lambda) with lambda = 72 deg from the horizontal is the cosine of
/// the benchmark's steer-axis tilt from the vertical. On both lane types (lanes.hpp): the
/// product's own functions (lane_math.hpp), once per interval of a BDP trial.
template <typename V>
V bdp_curvature(const ModelSpec& model, const V& delta, const V& phi1) {
  const double wheelbase = model.bdp.bicycle.w;
  const double w_r = model.bdp.rear_contact_to_cog;
  const V tan_delta = lane_tan(delta);
  const V beta = model.slip_angle == SlipAngleForm::linear
                     ? V(w_r * delta / wheelbase)
                     : lane_atan(V(w_r * tan_delta / wheelbase));
  return tan_delta * lane_cos(beta) / wheelbase * lane_cos(model.bdp.bicycle.lambda) /
         lane_cos(phi1);
}

}  // namespace bikeofc::core
