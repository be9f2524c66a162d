#pragma once
// Continuous-time linear delay equations x'(t) = A0 x(t) + sum_i A_i x(t - tau_i): the
// rightmost roots of their characteristic quasi-polynomial (MODEL.md section 5).

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace bikeofc::core {

/// x'(t) = A0 x(t) + sum_i terms[i].matrix x(t - terms[i].delay), delays > 0.
struct DelayTerm {
  Eigen::MatrixXd matrix;
  double delay;  // [s]
};
struct DelayEquation {
  Eigen::MatrixXd A0;
  std::vector<DelayTerm> terms;
};

struct CharacteristicRoots {
  /// Rightmost roots, refined by Newton, by decreasing real part (complex pairs both kept).
  std::vector<std::complex<double>> roots;
  double spectral_abscissa;  // max real part of `roots` (the rightmost root's)
  bool stable;               // spectral_abscissa < 0
  /// Smallest singular value of Delta(s) at the rightmost root, relative to |s| + |A0| +
  /// sum_i |A_i| |exp(-s tau_i)| (Frobenius norms): about machine precision when converged.
  double residual;
};

/// Rightmost characteristic roots of `equation`: the eigenvalues of the Chebyshev
/// collocation of the infinitesimal generator on [-tau_max, 0] with `nodes` + 1 nodes
/// (Breda, Maset and Vermiglio 2005), the `count` rightmost of them each refined by Newton
/// on det Delta(s) = 0, Delta(s) = s I - A0 - sum_i A_i exp(-s tau_i), with the step
/// 1 / trace(Delta(s)^-1 Delta'(s)) (Jacobi's formula), which needs no determinant.
/// @throws std::invalid_argument for mismatched sizes, a delay <= 0 or not finite, nodes < 2.
CharacteristicRoots rightmost_roots(const DelayEquation& equation, int nodes = 40, int count = 8);

}  // namespace bikeofc::core
