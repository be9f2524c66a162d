// Evenly and geometrically spaced values (experiment_spec.hpp): the values of a sweep's
// linspace and logspace axes.

#include <cmath>

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec {

// linspace and logspace compute each value alone (linspace_value, logspace_value): the
// lazy expansion of an axis gives the same bits as the whole list.
double linspace_value(double a, double b, std::int64_t n, std::int64_t i) {
  if (n == 1) return a;
  if (i + 1 == n) return b;  // exact, whatever the rounding of the steps
  const double step = (b - a) / static_cast<double>(n - 1);
  return a + static_cast<double>(i) * step;  // also for i = 0: a + 0 is +0 for a = -0
}

double logspace_value(double a, double b, std::int64_t n, std::int64_t i) {
  if (n == 1 || i == 0) return a;
  if (i + 1 == n) return b;
  const double log_ratio = std::log(b / a);
  return a * std::exp(log_ratio * static_cast<double>(i) / static_cast<double>(n - 1));
}

std::vector<double> linspace(double a, double b, std::int64_t n) {
  std::vector<double> values;
  if (n <= 0) return values;
  values.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) values.push_back(linspace_value(a, b, n, i));
  return values;
}

std::vector<double> logspace(double a, double b, std::int64_t n) {
  std::vector<double> values;
  if (n <= 0) return values;
  values.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) values.push_back(logspace_value(a, b, n, i));
  return values;
}

}  // namespace bikeofc::spec
