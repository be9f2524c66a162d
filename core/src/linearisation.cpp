#include "linearisation.hpp"

#include <unsupported/Eigen/AutoDiff>

#include "sdp_model.hpp"

namespace bikeofc::core {
namespace {

LinearStateSpace linearise_sdp(const ModelSpec& model, double speed) {
  using Derivatives = Eigen::Matrix<double, 8, 1>;  // d/d[x (6), z (2)]
  using Dual = Eigen::AutoDiffScalar<Derivatives>;
  const SdpConstants constants = sdp_constants(model, speed);
  Eigen::Matrix<Dual, 6, 1> x;
  Eigen::Matrix<Dual, 2, 1> z;
  for (int i = 0; i < 6; ++i) x(i) = Dual(0.0, 8, i);
  for (int i = 0; i < 2; ++i) z(i) = Dual(0.0, 8, 6 + i);
  const Eigen::Matrix<Dual, 6, 1> rate = sdp_derivative<Dual>(constants, x, z);
  LinearStateSpace out;
  for (int row = 0; row < 6; ++row) {
    out.A.row(row) = rate(row).derivatives().head<6>().transpose();
    out.B.row(row) = rate(row).derivatives().tail<2>().transpose();
  }
  return out;
}

}  // namespace

LinearStateSpace linearise(const ModelSpec& model, double speed) {
  return model.kind == ModelKind::sdp ? linearise_sdp(model, speed) : bdp_state_space(model, speed);
}

}  // namespace bikeofc::core
