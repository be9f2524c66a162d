// Quantiles and tail probabilities (distributions.hpp).

#include "bikeofc/analysis/distributions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bikeofc::analysis {
namespace {

// The continued fraction of the incomplete beta function (modified Lentz), for
// x < (a + 1) / (a + b + 2), where it converges fast.
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double epsilon = 1e-16;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double fraction = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double numerator = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + numerator * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + numerator / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    fraction *= d * c;
    numerator = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + numerator * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + numerator / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = d * c;
    fraction *= step;
    if (std::abs(step - 1.0) < epsilon) return fraction;
  }
  throw std::runtime_error("the incomplete beta continued fraction did not converge");
}

// The regularised incomplete beta function I_x(a, b).
double regularised_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0))
    return std::exp(log_front) * beta_continued_fraction(a, b, x) / a;
  return 1.0 - std::exp(log_front) * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double student_t_density(double t, double df) {
  return std::exp(std::lgamma((df + 1.0) / 2.0) - std::lgamma(df / 2.0) -
                  0.5 * std::log(df * std::numbers::pi) -
                  (df + 1.0) / 2.0 * std::log1p(t * t / df));
}

void check_probability(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("a probability must be in (0, 1)");
}

}  // namespace

double normal_quantile(double p) {
  check_probability(p);
  // Acklam's rational approximation (relative error below 1.2e-9), then one Halley step on
  // erfc, which brings it to machine precision.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double low = 0.02425;
  double x;
  if (p < low || p > 1.0 - low) {
    const double q = std::sqrt(-2.0 * std::log(p < low ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - low) x = -x;
  } else {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double error = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = error * std::sqrt(2.0 * std::numbers::pi) * std::exp(x * x / 2.0);
  return x - u / (1.0 + x * u / 2.0);
}

double student_t_cdf(double t, double df) {
  if (!(df > 0.0)) throw std::invalid_argument("degrees of freedom must be positive");
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = 0.5 * regularised_beta(df / 2.0, 0.5, df / (df + t * t));
  return t > 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  check_probability(p);
  if (!(df > 0.0)) throw std::invalid_argument("degrees of freedom must be positive");
  if (p == 0.5) return 0.0;
  if (df >= 1e5) {
    // The incomplete beta's log-gamma terms cancel badly at huge df; there the Cornish-Fisher
    // expansion in 1/df (Abramowitz and Stegun 26.7.5), whose next term is below 1e-15 z^9 / df^4.
    const double z = normal_quantile(p), z2 = z * z;
    const double g1 = (z2 + 1.0) * z / 4.0;
    const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
    const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
    return z + (g1 + (g2 + g3 / df) / df) / df;
  }
  // Bracket the root, then Newton steps on the CDF kept inside the bracket (bisection when a
  // step would leave it).
  double low = -1.0, high = 1.0;
  while (student_t_cdf(low, df) > p) low *= 2.0;
  while (student_t_cdf(high, df) < p) high *= 2.0;
  double t = std::clamp(normal_quantile(p), low, high);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double residual = student_t_cdf(t, df) - p;
    if (residual > 0.0) {
      high = t;
    } else {
      low = t;
    }
    double next = t - residual / student_t_density(t, df);
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    if (std::abs(next - t) <= 1e-14 * (1.0 + std::abs(t))) return next;
    t = next;
  }
  return t;
}

double binomial_half_cdf(std::int64_t k, std::int64_t n) {
  if (n < 0 || k < 0 || k > n) throw std::invalid_argument("binomial_half_cdf needs 0 <= k <= n");
  if (k == n) return 1.0;
  // P(X <= k) = I_{1/2}(n - k, k + 1).
  return regularised_beta(static_cast<double>(n - k), static_cast<double>(k + 1), 0.5);
}

}  // namespace bikeofc::analysis
