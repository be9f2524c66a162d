// Paired and unpaired comparisons of two sweep points (comparison.hpp).

#include "bikeofc/analysis/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "bikeofc/analysis/distributions.hpp"

namespace bikeofc::analysis {
namespace {

Interval clamped(Interval interval, double low, double high) {
  return {std::max(interval.low, low), std::min(interval.high, high)};
}

}  // namespace

SampleMoments sample_moments(std::span<const double> values) {
  const auto n = static_cast<std::int64_t>(values.size());
  if (n == 0) return {};
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(n);
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  return {n, mean, n > 1 ? squares / static_cast<double>(n - 1) : 0.0};
}

Interval wilson_interval(std::int64_t events, std::int64_t n, double z) {
  if (n <= 0 || events < 0 || events > n)
    throw std::invalid_argument("wilson_interval needs 0 <= events <= n, n > 0");
  const double x = static_cast<double>(events), count = static_cast<double>(n);
  const double z2 = z * z;
  const double centre = (x + z2 / 2.0) / (count + z2);
  const double half = z * std::sqrt(x * (count - x) / count + z2 / 4.0) / (count + z2);
  return clamped({centre - half, centre + half}, 0.0, 1.0);
}

Interval newcombe_paired_difference(const PairedCounts& t, double z) {
  const std::int64_t n = t.pairs();
  if (n <= 0) throw std::invalid_argument("newcombe_paired_difference needs at least one pair");
  const double count = static_cast<double>(n);
  const double p1 = static_cast<double>(t.both + t.first_only) / count;
  const double p2 = static_cast<double>(t.both + t.second_only) / count;
  const Interval w1 = wilson_interval(t.both + t.first_only, n, z);
  const Interval w2 = wilson_interval(t.both + t.second_only, n, z);
  // The phi coefficient of the 2x2 table, in doubles (the product of the margins of a
  // million pairs overflows 64-bit integers).
  const double a = static_cast<double>(t.both), b = static_cast<double>(t.first_only);
  const double c = static_cast<double>(t.second_only), d = static_cast<double>(t.neither);
  const double margins = (a + b) * (c + d) * (a + c) * (b + d);
  const double phi = margins == 0.0 ? 0.0 : (a * d - b * c) / std::sqrt(margins);
  const double theta = p1 - p2;
  const double below = std::sqrt(std::max(0.0, (p1 - w1.low) * (p1 - w1.low) -
                                                   2.0 * phi * (p1 - w1.low) * (w2.high - p2) +
                                                   (w2.high - p2) * (w2.high - p2)));
  const double above = std::sqrt(std::max(0.0, (w1.high - p1) * (w1.high - p1) -
                                                   2.0 * phi * (w1.high - p1) * (p2 - w2.low) +
                                                   (p2 - w2.low) * (p2 - w2.low)));
  return clamped({theta - below, theta + above}, -1.0, 1.0);
}

Interval newcombe_unpaired_difference(std::int64_t x1, std::int64_t n1, std::int64_t x2,
                                      std::int64_t n2, double z) {
  const double p1 = static_cast<double>(x1) / static_cast<double>(n1);
  const double p2 = static_cast<double>(x2) / static_cast<double>(n2);
  const Interval w1 = wilson_interval(x1, n1, z);
  const Interval w2 = wilson_interval(x2, n2, z);
  const double theta = p1 - p2;
  const double below = std::hypot(p1 - w1.low, w2.high - p2);
  const double above = std::hypot(w1.high - p1, p2 - w2.low);
  return clamped({theta - below, theta + above}, -1.0, 1.0);
}

double mcnemar_exact_p(std::int64_t first_only, std::int64_t second_only) {
  const std::int64_t discordant = first_only + second_only;
  if (discordant == 0) return 1.0;
  return std::min(1.0, 2.0 * binomial_half_cdf(std::min(first_only, second_only), discordant));
}

MeanDifference paired_mean_difference(std::span<const double> a, std::span<const double> b,
                                      double confidence) {
  if (a.size() != b.size() || a.size() < 2)
    throw std::invalid_argument("paired_mean_difference needs two samples of the same size >= 2");
  std::vector<double> differences(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) differences[i] = a[i] - b[i];
  const SampleMoments m = sample_moments(differences);
  const double df = static_cast<double>(a.size() - 1);
  const double half = student_t_quantile(0.5 + confidence / 2.0, df) *
                      std::sqrt(m.variance / static_cast<double>(a.size()));
  return {m.mean, {m.mean - half, m.mean + half}, df, static_cast<std::int64_t>(a.size())};
}

MeanDifference welch_mean_difference(std::span<const double> a, std::span<const double> b,
                                     double confidence) {
  if (a.size() < 2 || b.size() < 2)
    throw std::invalid_argument("welch_mean_difference needs two samples of size >= 2");
  return welch_mean_difference(sample_moments(a), sample_moments(b), confidence);
}

MeanDifference welch_mean_difference(const SampleMoments& a, const SampleMoments& b,
                                     double confidence) {
  if (a.count < 2 || b.count < 2)
    throw std::invalid_argument("welch_mean_difference needs two samples of size >= 2");
  const double na = static_cast<double>(a.count), nb = static_cast<double>(b.count);
  const double va = a.variance / na, vb = b.variance / nb;
  const double se2 = va + vb;
  const double df =
      se2 == 0.0 ? na + nb - 2.0 : se2 * se2 / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  const double half = student_t_quantile(0.5 + confidence / 2.0, df) * std::sqrt(se2);
  const double difference = a.mean - b.mean;
  return {difference, {difference - half, difference + half}, df, std::min(a.count, b.count)};
}

}  // namespace bikeofc::analysis
