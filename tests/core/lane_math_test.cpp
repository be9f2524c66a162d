// The product's own sin, cos, tan, log and exp (core/src/lane_math.hpp): accuracy against the
// C library's long double functions (64-bit significands, 11 bits more than a double), the
// special values, and the claim the batched trial rests on: lane i of a batch computes the
// double's result bit for bit.

#include "lane_math.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace bikeofc::core {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// |value - exact| in units in the last place of the double nearest to `exact`.
double ulp_error(double value, long double exact) {
  const double nearest = static_cast<double>(exact);
  const double magnitude = std::abs(nearest);
  const double ulp = magnitude < std::numeric_limits<double>::min()
                         ? std::numeric_limits<double>::denorm_min()
                         : std::nextafter(magnitude, HUGE_VAL) - magnitude;
  return static_cast<double>(std::abs(static_cast<long double>(value) - exact) / ulp);
}

struct Range {
  const char* name;
  double low, high;
};

// The trial's angles (a fall ends a trial long before pi/2), a few turns, and the whole range
// the reduction handles itself.
const Range trig_ranges[] = {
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
    for (const Range& range : trig_ranges) {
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
  const Range ranges[] = {{"(0, 1), the polar method's s", 0.0, 1.0},
                          {"(0, 2^-1000)", 0.0, 0x1p-1000},
                          {"(1, 1e300)", 1.0, 1e300}};
  for (const Range& range : ranges) {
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
}

}  // namespace
}  // namespace bikeofc::core
