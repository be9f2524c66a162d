#pragma once
// The quantiles and tail probabilities the comparisons need (no dependency for three
// functions). Accurate to about 1e-12 relative, which tests check against tabulated values.

#include <cstdint>

namespace bikeofc::analysis {

/// The standard normal quantile: Phi(z) = p, 0 < p < 1.
double normal_quantile(double p);

/// Student's t quantile with `df` > 0 degrees of freedom: P(T <= t) = p, 0 < p < 1.
double student_t_quantile(double p, double df);

/// P(T <= t) for Student's t with `df` degrees of freedom (to about 1e-12 for df below 1e5;
/// the quantile switches to an expansion above).
double student_t_cdf(double t, double df);

/// P(X <= k) for X ~ Binomial(n, 1/2), 0 <= k <= n, computed in log space so that n of
/// millions is fine.
double binomial_half_cdf(std::int64_t k, std::int64_t n);

}  // namespace bikeofc::analysis
