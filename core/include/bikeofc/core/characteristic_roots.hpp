#pragma once
// Continuous-time linear delay equations, retarded x'(t) = A0 x(t) + sum_i A_i x(t - tau_i) or
// of neutral type x'(t) + sum_j B_j x'(t - sigma_j) = A0 x(t) + sum_i A_i x(t - tau_i): the
// rightmost roots of their characteristic quasi-polynomial and the stability of the neutral
// part (MODEL.md sections 5 and 7).

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace bikeofc::core {

/// x'(t) + sum_j neutral[j].matrix x'(t - neutral[j].delay)
///     = A0 x(t) + sum_i terms[i].matrix x(t - terms[i].delay), delays > 0.
/// Without neutral terms the equation is retarded.
struct DelayTerm {
  Eigen::MatrixXd matrix;
  double delay;  // [s]
};
struct DelayEquation {
  Eigen::MatrixXd A0;
  std::vector<DelayTerm> terms;
  std::vector<DelayTerm> neutral;  // the B_j and sigma_j of the delayed derivatives
};

/// The difference operator x(t) + sum_j B_j x(t - sigma_j) of a neutral equation: the
/// characteristic roots accumulate on vertical lines at the real parts of its roots, whose
/// supremum c_D no Newton-refined root reveals, so a neutral equation is stable only if
/// c_D < 0 (strong stability, Hale). How it was judged:
enum class DifferenceOperatorCheck {
  none,       // a retarded equation: no difference operator, c_D = -infinity
  companion,  // commensurate delays sigma_j = m_j sigma: its roots e^{s sigma} are the
              // eigenvalues of a block companion matrix; radius = their largest modulus,
              // c_D = ln(radius) / sigma exactly
  norm_bound  // incommensurate delays: radius = sum_j ||B_j||_2, sufficient for c_D < 0
              // if < 1 (then c_D <= 0 is all that is known: abscissa is NaN)
};
struct DifferenceOperatorStability {
  DifferenceOperatorCheck check = DifferenceOperatorCheck::none;
  double radius = 0.0;      // see DifferenceOperatorCheck; stable iff radius < 1
  double abscissa = 0.0;    // c_D [1/s] (companion), -infinity (none), NaN (norm_bound)
  double base_delay = 0.0;  // sigma of the companion check [s]
  bool stable = true;
};

/// The difference operator of `equation` judged as DifferenceOperatorCheck says.
/// @throws std::invalid_argument as rightmost_roots does.
DifferenceOperatorStability difference_operator_stability(const DelayEquation& equation);

struct CharacteristicRoots {
  /// Rightmost roots, refined by Newton, by decreasing real part (complex pairs both kept).
  std::vector<std::complex<double>> roots;
  double spectral_abscissa;  // max real part of `roots` (the rightmost root's)
  /// spectral_abscissa < 0 and, for a neutral equation, difference.stable: a neutral loop is
  /// never called stable while its essential spectrum is not.
  bool stable;
  /// Smallest singular value of Delta(s) at the rightmost root, relative to |s| (1 + sum_j
  /// |B_j| |exp(-s sigma_j)|) + |A0| + sum_i |A_i| |exp(-s tau_i)| (Frobenius norms): about
  /// machine precision when converged.
  double residual;
  DifferenceOperatorStability difference;
};

/// Rightmost characteristic roots of `equation`: the eigenvalues of the Chebyshev
/// collocation of the infinitesimal generator on [-tau_max, 0] with `nodes` + 1 nodes
/// (Breda, Maset and Vermiglio 2005; for a neutral equation the splicing condition holds the
/// collocation polynomial's derivative at -sigma_j too), the `count` rightmost of them each
/// refined by Newton on det Delta(s) = 0,
/// Delta(s) = s (I + sum_j B_j exp(-s sigma_j)) - A0 - sum_i A_i exp(-s tau_i), with the step
/// 1 / trace(Delta(s)^-1 Delta'(s)) (Jacobi's formula), which needs no determinant; and the
/// difference operator (difference_operator_stability).
/// @throws std::invalid_argument for mismatched sizes, a delay <= 0 or not finite, nodes < 2.
CharacteristicRoots rightmost_roots(const DelayEquation& equation, int nodes = 40, int count = 8);

}  // namespace bikeofc::core
