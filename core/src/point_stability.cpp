// The stability analysis of a sweep point (point_stability.hpp; MODEL.md section 5).

#include "bikeofc/core/point_stability.hpp"

#include <cmath>
#include <stdexcept>

#include "bikeofc/core/lqg_design.hpp"
#include "bikeofc/core/pd_rider_linearisation.hpp"
#include "ofc_loop_matrix.hpp"
#include "spectral_radius.hpp"

namespace bikeofc::core {

DiscreteStability discrete_stability(const PointSpec& spec) {
  throw_if_invalid(spec);
  if (spec.controller.kind() == ControllerKind::pd_delay) {
    const Eigen::MatrixXd loop = pd_rider_discrete_loop(spec);
    const double radius = spectral_radius(loop);
    const double h = spec.trial.control_interval();
    return {radius, radius < 1.0, 0, 0, h, static_cast<int>(loop.rows())};
  }
  const LqgDesign design = design_lqg(spec);
  const DelayedLoop loop = delayed_closed_loop(spec, design);
  const double radius = spectral_radius(loop.matrix);
  return {radius,
          radius < 1.0,
          loop.motor_intervals,
          loop.sensory_intervals,
          spec.trial.control_interval(),
          static_cast<int>(loop.matrix.rows())};
}

PointStability point_stability(const PointSpec& spec) {
  PointStability out;
  out.sampled = discrete_stability(spec);
  if (spec.controller.kind() == ControllerKind::pd_delay) {
    const CharacteristicRoots roots = pd_rider_continuous_stability(spec);
    out.continuous =
        ContinuousStability{.spectral_abscissa = roots.spectral_abscissa,
                            .rightmost_frequency = std::abs(roots.roots.front().imag()),
                            .stable = roots.stable,
                            .residual = roots.residual};
  }
  return out;
}

}  // namespace bikeofc::core
