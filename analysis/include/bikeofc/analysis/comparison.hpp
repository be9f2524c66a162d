#pragma once
// Comparisons of two sweep points: the difference in skid probability and in the mean of a
// trial measure, with confidence intervals. With common random numbers (trial k of both
// points driven by the same noise) the trials pair up and the intervals are the paired ones;
// otherwise the points are independent samples.

#include <cstdint>
#include <span>

namespace bikeofc::analysis {

struct Interval {
  double low;
  double high;
};

/// Wilson's score interval for a proportion of `events` in `n` trials at the two-sided normal
/// quantile z (1.96 for 95%). n > 0.
Interval wilson_interval(std::int64_t events, std::int64_t n, double z);

/// The 2x2 table of paired binary outcomes (an event is a skid) of points 1 and 2.
struct PairedCounts {
  std::int64_t both = 0;         // a: both skid
  std::int64_t first_only = 0;   // b: only point 1 skids
  std::int64_t second_only = 0;  // c: only point 2 skids
  std::int64_t neither = 0;      // d
  std::int64_t pairs() const { return both + first_only + second_only + neither; }
};

/// p1 - p2 = (b - c) / n and its interval by Newcombe's hybrid score method for paired data
/// (Newcombe 1998, Stat Med 17:2635, method 10): the Wilson intervals of p1 and p2 combined
/// with the phi correlation of the table (phi = 0 when a margin is empty). pairs() > 0.
Interval newcombe_paired_difference(const PairedCounts& counts, double z);

/// p1 - p2 of independent samples x1/n1 and x2/n2 by Newcombe's hybrid score method
/// (Newcombe 1998, Stat Med 17:873, method 10). n1, n2 > 0.
Interval newcombe_unpaired_difference(std::int64_t x1, std::int64_t n1, std::int64_t x2,
                                      std::int64_t n2, double z);

/// McNemar's exact test of p1 = p2 from the discordant counts: the two-sided binomial
/// p-value min(1, 2 P(X <= min(b, c))), X ~ Binomial(b + c, 1/2); 1 when b + c = 0.
double mcnemar_exact_p(std::int64_t first_only, std::int64_t second_only);

struct MeanDifference {
  double difference = 0.0;  // mean of point 1 minus mean of point 2
  Interval interval{0.0, 0.0};
  double degrees_of_freedom = 0.0;
  std::int64_t count = 0;  // pairs (paired) or the smaller sample (unpaired)
};

/// The mean of a_i - b_i and its Student t interval (df = n - 1) at `confidence`. a and b of
/// the same size >= 2.
MeanDifference paired_mean_difference(std::span<const double> a, std::span<const double> b,
                                      double confidence);

/// mean(a) - mean(b) of independent samples and Welch's t interval (Welch-Satterthwaite df)
/// at `confidence`. Sizes >= 2.
MeanDifference welch_mean_difference(std::span<const double> a, std::span<const double> b,
                                     double confidence);

/// A sample as its size, mean and variance (with n - 1): what Welch's interval needs, from
/// the values or from merged sufficient statistics (a "store": "summary" experiment's).
struct SampleMoments {
  std::int64_t count = 0;
  double mean = 0.0;
  double variance = 0.0;
};
/// The moments of `values` (the variance 0 below two values).
SampleMoments sample_moments(std::span<const double> values);
/// As above from the two samples' moments. Counts >= 2.
MeanDifference welch_mean_difference(const SampleMoments& a, const SampleMoments& b,
                                     double confidence);

}  // namespace bikeofc::analysis
