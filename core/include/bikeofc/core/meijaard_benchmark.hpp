#pragma once
// The Meijaard et al. (2007) linearised bicycle ([MP]): M q'' + v C1 q' + (g K0 + v^2 K2) q = f
// with q = [phi, delta] (rear-frame roll, steer) in MP's order, from the 25 design
// parameters by the formulas of [MP] Appendix A.

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace bikeofc::core {

/// The 25 design parameters of [MP] Table 1 (plus g). Names as in [MP]; lambda is the steer
/// axis tilt from the vertical [rad].
struct BenchmarkDesignParameters {
  double w, c, lambda, g;
  double rR, mR, IRxx, IRyy;                  // rear wheel
  double xB, zB, mB, IBxx, IByy, IBzz, IBxz;  // rear body and frame
  double xH, zH, mH, IHxx, IHyy, IHzz, IHxz;  // front handlebar and fork
  double rF, mF, IFxx, IFyy;                  // front wheel

  /// [MP] Table 1: the published benchmark bicycle.
  static BenchmarkDesignParameters meijaard2007();
  /// tests/reference/bdp_parameters.json: the benchmark with [M]'s changes made concrete.
  static BenchmarkDesignParameters bdp_default();
};

/// The four coefficient matrices, in [MP]'s order q = [phi, delta].
struct BenchmarkMatrices {
  Eigen::Matrix2d M;
  Eigen::Matrix2d C1;
  Eigen::Matrix2d K0;
  Eigen::Matrix2d K2;
};

/// [MP] Appendix A. @throws std::invalid_argument if a mass or the wheelbase is not positive.
BenchmarkMatrices benchmark_matrices(const BenchmarkDesignParameters& p);

/// The four eigenvalues of the uncontrolled benchmark at speed v (state [phi, delta, phi',
/// delta']).
std::vector<std::complex<double>> benchmark_eigenvalues(const BenchmarkMatrices& m, double g,
                                                        double v);

/// Speeds at which the benchmark's self-stable range begins (weave: a complex pair crosses
/// into the left half plane) and ends (capsize: a real eigenvalue crosses into the right).
struct SelfStabilitySpeeds {
  double weave;
  double capsize;
};
/// Found by bracketing and bisection on the eigenvalues to 1e-9 m/s.
/// @throws std::runtime_error if no crossing is found in (0, 20] m/s.
SelfStabilitySpeeds self_stability_speeds(const BenchmarkMatrices& m, double g);

}  // namespace bikeofc::core
