// The product's own sin, cos, tan, atan, atan2, log and exp (core/src/lanes/lane_math.hpp):
// accuracy against the C library's long double functions (64-bit significands, 11 bits more than a
// double), the special values, and the claim the batched trial rests on: lane i of a batch computes
// the double's result bit for bit.

#include "lanes/lane_math.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::same_bits;

// |value - exact| in units in the last place of the double nearest to `exact`.
double ulp_error(double value, long double exact) {
  const double nearest = static_cast<double>(exact);
  const double magnitude = std::abs(nearest);
  const double ulp = magnitude < std::numeric_limits<double>::min()
                         ? std::numeric_limits<double>::denorm_min()
                         : std::nextafter(magnitude, HUGE_VAL) - magnitude;
  return static_cast<double>(std::abs(static_cast<long double>(value) - exact) / ulp);
}

struct ArgumentRange {
  const char* name;
  double low, high;
};

// The trial's angles (a fall ends a trial long before pi/2), a few turns, and the whole range
// the reduction handles itself.
const ArgumentRange trig_ranges[] = {
    {"trial angles", -std::numbers::pi / 2, std::numbers::pi / 2},
    {"a few turns", -20.0, 20.0},
    {"reduction limit", -lane_trig_reduction_limit, lane_trig_reduction_limit},
};

std::vector<double> uniform(double low, double high, int count, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> distribution(low, high);
  std::vector<double> values(static_cast<std::size_t>(count));
  for (double& v : values) v = distribution(engine);
  return values;
}

constexpr int samples_per_range = 400'000;  // 1.2 million per function over the three ranges

struct Function {
  const char* name;
  double (*own)(double);
  long double (*exact)(long double);
  double max_ulp;
};

const Function trig_functions[] = {
    {"sin", [](double x) { return lane_sin(x); }, [](long double x) { return sinl(x); }, 1.0},
    {"cos", [](double x) { return lane_cos(x); }, [](long double x) { return cosl(x); }, 1.0},
    // tan as sin r / cos r: two errors below 0.8 ulp and a division (2.05 ulp measured).
    {"tan", [](double x) { return lane_tan(x); }, [](long double x) { return tanl(x); }, 2.5},
};

TEST(LaneMath, TrigonometricFunctionsAreWithinTheirUlpBoundsOverTheTrialRanges) {
  for (const Function& f : trig_functions) {
    for (const ArgumentRange& range : trig_ranges) {
      double worst = 0.0, worst_at = 0.0;
      for (const double x : uniform(range.low, range.high, samples_per_range, 7)) {
        const double error = ulp_error(f.own(x), f.exact(x));
        if (error > worst) worst = error, worst_at = x;
      }
      RecordProperty(std::string(f.name) + " max ulp, " + range.name, std::to_string(worst));
      std::printf("%s on %s: max error %.3f ulp (at %a)\n", f.name, range.name, worst, worst_at);
      EXPECT_LE(worst, f.max_ulp) << f.name << " on " << range.name << " at " << worst_at;
    }
  }
}

TEST(LaneMath, LogIsWithinOneUlpOverThePolarMethodsRangeAndBeyond) {
  const ArgumentRange ranges[] = {{"(0, 1), the polar method's s", 0.0, 1.0},
                                  {"(0, 2^-1000)", 0.0, 0x1p-1000},
                                  {"(1, 1e300)", 1.0, 1e300}};
  for (const ArgumentRange& range : ranges) {
    double worst = 0.0;
    for (double x : uniform(range.low, range.high, samples_per_range, 11)) {
      if (x == 0.0) continue;
      worst = std::max(worst, ulp_error(lane_log(x), logl(x)));
    }
    std::printf("log on %s: max error %.3f ulp\n", range.name, worst);
    EXPECT_LE(worst, 1.0) << range.name;
  }
  // Near 1, where log x is small and the short path of e_log.c is taken.
  double worst = 0.0;
  for (double x : uniform(1.0 - 0x1p-19, 1.0 + 0x1p-19, samples_per_range, 13))
    worst = std::max(worst, ulp_error(lane_log(x), logl(x)));
  std::printf("log near 1: max error %.3f ulp\n", worst);
  EXPECT_LE(worst, 1.0);
}

TEST(LaneMath, ExpIsWithinOneUlpOverTheStepControlsRange) {
  double worst = 0.0;
  for (double x : uniform(-20.0, 20.0, samples_per_range, 17))
    worst = std::max(worst, ulp_error(lane_exp(x), expl(x)));
  for (double x : uniform(-700.0, 700.0, samples_per_range, 19))
    worst = std::max(worst, ulp_error(lane_exp(x), expl(x)));
  std::printf("exp on [-700, 700]: max error %.3f ulp\n", worst);
  EXPECT_LE(worst, 1.0);
}

TEST(LaneMath, SpecialValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = HUGE_VAL;
  EXPECT_TRUE(same_bits(lane_sin(0.0), 0.0));
  EXPECT_TRUE(same_bits(lane_sin(-0.0), -0.0));
  EXPECT_TRUE(same_bits(lane_tan(-0.0), -0.0));
  EXPECT_EQ(lane_cos(0.0), 1.0);
  EXPECT_EQ(lane_cos(-0.0), 1.0);
  // Tiny arguments: sin x = tan x = x, cos x = 1, exactly.
  EXPECT_EQ(lane_sin(1e-300), 1e-300);
  EXPECT_EQ(lane_tan(-1e-20), -1e-20);
  EXPECT_EQ(lane_cos(1e-9), 1.0);
  for (const double bad : {nan, inf, -inf}) {
    EXPECT_TRUE(std::isnan(lane_sin(bad))) << bad;
    EXPECT_TRUE(std::isnan(lane_cos(bad))) << bad;
    EXPECT_TRUE(std::isnan(lane_tan(bad))) << bad;
  }
  // Beyond the reduction's limit the C library's value.
  for (const double large : {1e5 + 1.0, -3e7, 1e300}) {
    EXPECT_TRUE(same_bits(lane_sin(large), std::sin(large))) << large;
    EXPECT_TRUE(same_bits(lane_cos(large), std::cos(large))) << large;
    EXPECT_TRUE(same_bits(lane_tan(large), std::tan(large))) << large;
  }
  EXPECT_TRUE(same_bits(lane_log(1.0), 0.0));
  EXPECT_EQ(lane_log(0.0), -inf);
  EXPECT_EQ(lane_log(-0.0), -inf);
  EXPECT_EQ(lane_log(inf), inf);
  EXPECT_TRUE(std::isnan(lane_log(-1.0)));
  EXPECT_TRUE(std::isnan(lane_log(nan)));
  EXPECT_EQ(lane_log(2.0), std::numbers::ln2);
  EXPECT_LE(ulp_error(lane_log(std::numeric_limits<double>::denorm_min()),
                      logl(std::numeric_limits<double>::denorm_min())),
            1.0);
  EXPECT_EQ(lane_exp(0.0), 1.0);
  EXPECT_EQ(lane_exp(-inf), 0.0);
  EXPECT_EQ(lane_exp(inf), inf);
}

TEST(LaneMath, AtanIsWithinOneUlpAndAtan2WithinTwo) {
  double worst_atan = 0.0;
  for (const ArgumentRange& range :
       {ArgumentRange{"small", -0.5, 0.5}, ArgumentRange{"moderate", -3.0, 3.0},
        ArgumentRange{"large", -1e20, 1e20}}) {
    for (double x : uniform(range.low, range.high, samples_per_range / 2, 59))
      worst_atan = std::max(worst_atan, ulp_error(lane_atan(x), atanl(x)));
  }
  std::printf("atan: max error %.3f ulp\n", worst_atan);
  EXPECT_LE(worst_atan, 1.0);
  // atan2 over every quadrant, for the CoG lean's arguments (x near 1, |y| below it) and
  // for points of any direction and magnitude ratio.
  double worst_atan2 = 0.0;
  const auto ys = uniform(-2.0, 2.0, samples_per_range, 61);
  const auto xs = uniform(-2.0, 2.0, samples_per_range, 67);
  const auto scales = uniform(-70.0, 70.0, samples_per_range, 71);
  for (std::size_t i = 0; i < ys.size(); ++i) {
    const double y = ys[i], x = xs[i];
    worst_atan2 = std::max(worst_atan2, ulp_error(lane_atan2(y, x), atan2l(y, x)));
    const double far = std::ldexp(y, static_cast<int>(scales[i]));
    worst_atan2 = std::max(worst_atan2, ulp_error(lane_atan2(far, x), atan2l(far, x)));
  }
  // fdlibm's e_atan2.c rounds y / x before its atan: within 2 ulp (as Java's StrictMath,
  // which is fdlibm, specifies), 1.45 measured here.
  std::printf("atan2: max error %.3f ulp\n", worst_atan2);
  EXPECT_LE(worst_atan2, 2.0);
}

TEST(LaneMath, Atan2SpecialValuesAreTheCLibrarys) {
  const double inf = HUGE_VAL;
  const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-310, -1e-310, 1e308, -1e308, inf, -inf};
  for (const double y : values)
    for (const double x : values)
      EXPECT_TRUE(same_bits(lane_atan2(y, x), std::atan2(y, x)))
          << "atan2(" << y << ", " << x << ")";
  EXPECT_TRUE(std::isnan(lane_atan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(lane_atan2(1.0, std::nan(""))));
  EXPECT_TRUE(std::isnan(lane_atan(std::nan(""))));
  EXPECT_TRUE(same_bits(lane_atan(-0.0), -0.0));
  EXPECT_EQ(lane_atan(inf), std::atan(inf));
  EXPECT_EQ(lane_atan(-inf), std::atan(-inf));
}

// Arguments of every kind the lanes may meet: small, reduced in every quadrant, beyond the
// limit (the per-lane fallback), and not finite.
std::vector<double> mixed_arguments() {
  std::vector<double> values = uniform(-4.0, 4.0, 20'000, 23);
  for (double x : uniform(-2e5, 2e5, 20'000, 29)) values.push_back(x);
  for (double x : uniform(-1e-8, 1e-8, 2'000, 31)) values.push_back(x);
  for (double x : {0.0, -0.0, HUGE_VAL, -HUGE_VAL, std::nan(""), 1e300, -1e-310})
    values.push_back(x);
  std::shuffle(values.begin(), values.end(), std::mt19937_64(37));
  return values;
}

template <typename Batch, typename Apply>
int lanes_differing_from_doubles(const std::vector<double>& values, Apply apply) {
  constexpr std::size_t width = Batch::size;
  int differing = 0;
  for (std::size_t i = 0; i + width <= values.size(); i += width) {
    const auto lanes = Lanes<Batch>::to_array(apply(Batch::load_unaligned(&values[i])));
    for (std::size_t lane = 0; lane < width; ++lane)
      differing += !same_bits(lanes[lane], apply(values[i + lane]));
  }
  return differing;
}

TEST(LaneMath, EveryLaneOfABatchIsTheDoublesResultBitForBit) {
  const std::vector<double> values = mixed_arguments();
  ASSERT_GE(NativeBatch::size, 2u) << "this build has no batch wider than a double";
  EXPECT_EQ(lanes_differing_from_doubles<NativeBatch>(
                values, [](const auto& x) { return lane_sincos(x).sin; }),
            0);
  EXPECT_EQ(lanes_differing_from_doubles<NativeBatch>(
                values, [](const auto& x) { return lane_sincos(x).cos; }),
            0);
  EXPECT_EQ(
      lanes_differing_from_doubles<NativeBatch>(values, [](const auto& x) { return lane_tan(x); }),
      0);
  EXPECT_EQ(
      lanes_differing_from_doubles<NativeBatch>(values, [](const auto& x) { return lane_atan(x); }),
      0);
  // atan2 of each argument against its neighbour in the shuffled list (every sign, zero,
  // infinity and NaN pairing with the others).
  std::vector<double> others(values.size());
  std::rotate_copy(values.begin(), values.begin() + 1, values.end(), others.begin());
  int differing = 0;
  for (std::size_t i = 0; i + NativeBatch::size <= values.size(); i += NativeBatch::size) {
    const auto lanes = Lanes<NativeBatch>::to_array(lane_atan2(
        NativeBatch::load_unaligned(&values[i]), NativeBatch::load_unaligned(&others[i])));
    for (std::size_t lane = 0; lane < NativeBatch::size; ++lane)
      differing += !same_bits(lanes[lane], lane_atan2(values[i + lane], others[i + lane]));
  }
  EXPECT_EQ(differing, 0);
}

// Positive normal arguments of the logarithm in lanes: the polar method's s in (0, 1), those
// next to 1 and to the powers of two (e_log.c's near-one form, both ends of its mantissa
// test), and the extremes of the normal range.
std::vector<double> normal_log_arguments() {
  std::vector<double> values = uniform(0.0, 1.0, 20'000, 41);
  for (double x : uniform(1.0 - 1e-6, 1.0 + 1e-6, 4'000, 43)) values.push_back(x);
  for (double x : uniform(1.38, 1.43, 4'000, 47)) values.push_back(x);  // 0x6147a, 0x6b851
  for (int e = -1022; e <= 1023; e += 7) {
    const double p = std::ldexp(1.0, e);
    for (double x : {p, std::nextafter(p, 0.0), std::nextafter(p, HUGE_VAL)}) values.push_back(x);
  }
  values.push_back(0x1p-1022);
  values.push_back(std::numeric_limits<double>::max());
  values.erase(std::remove_if(values.begin(), values.end(),
                              [](double x) { return !(x >= 0x1p-1022) || !std::isfinite(x); }),
               values.end());
  while (values.size() % 8 != 0) values.push_back(0.5);
  std::shuffle(values.begin(), values.end(), std::mt19937_64(53));
  return values;
}

TEST(LaneMath, TheLogarithmInLanesIsTheDoublesLogarithmBitForBit) {
  const std::vector<double> values = normal_log_arguments();
  int differing = 0;
  for (double x : values) differing += !same_bits(lane_log_of_normal(x), lane_log(x));
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(lanes_differing_from_doubles<NativeBatch>(
                values, [](const auto& x) { return lane_log_of_normal(x); }),
            0);
}

TEST(LaneMath, TheExponentialInLanesIsTheDoublesBitForBit) {
  std::vector<double> values = uniform(-20.0, 20.0, 20'000, 73);
  for (double x : uniform(-720.0, 720.0, 20'000, 79)) values.push_back(x);  // some beyond 700
  for (double x : {0.0, -0.0, 700.0, -700.0, HUGE_VAL, -HUGE_VAL, std::nan("")})
    values.push_back(x);
  while (values.size() % 8 != 0) values.push_back(1.0);
  std::shuffle(values.begin(), values.end(), std::mt19937_64(83));
  EXPECT_EQ(
      lanes_differing_from_doubles<NativeBatch>(values, [](const auto& x) { return lane_exp(x); }),
      0);
}

}  // namespace
}  // namespace bikeofc::core
