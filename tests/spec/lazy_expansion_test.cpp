// Lazy sweep expansion (issue 10, item 5): an ExperimentSpec keeps its axes, not its points;
// point(i) computes point i with the same bits and in the same order as the full expansion,
// and parsing a 1e6-point spec does not take memory proportional to its points.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;

// AddressSanitizer keeps freed blocks resident (its quarantine, 256 MB by default), so that
// the RSS under it says nothing about what the parser keeps.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

/// Resident set size of this process in bytes (/proc/self/statm, second field).
std::int64_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::int64_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

// 1000 x 1000 = 1e6 points x 10 trials: the issue's spec that took 1.1 GB. The axes are the
// object's keys in sorted order: noise (slowest), then speed_fraction.
const char* const kMillionPoints = R"({"name": "million", "model": "sdp", "trials": 10,
    "sweep": {"speed_fraction": {"linspace": [0.5, 1.5, 1000]}, "noise": {"logspace": [0.001, 0.05, 1000]}}})";

// The values of the expansion as the parser computed them before it became lazy (the
// formulas of linspace and logspace, written out here independently of the parser).
double old_linspace(double a, double b, std::int64_t n, std::int64_t i) {
  if (i + 1 == n) return b;
  const double step = (b - a) / static_cast<double>(n - 1);
  return a + static_cast<double>(i) * step;
}
double old_logspace(double a, double b, std::int64_t n, std::int64_t i) {
  if (i == 0) return a;
  if (i + 1 == n) return b;
  const double log_ratio = std::log(b / a);
  return a * std::exp(log_ratio * static_cast<double>(i) / static_cast<double>(n - 1));
}

TEST(LazyExpansion, MillionPointSpecParsesWithoutMemoryProportionalToItsPoints) {
  const std::int64_t before = resident_bytes();
  const auto specs = parse_spec_text(kMillionPoints);
  const std::int64_t growth = resident_bytes() - before;
  ASSERT_EQ(specs.size(), 1u);
  EXPECT_EQ(specs[0].point_count(), 1'000'000);
  EXPECT_EQ(specs[0].results_total(), 10'000'000);
  // The materialised points took about 1 KB each (1 GB); the axes take a few bytes.
  if (kAddressSanitizer) GTEST_SKIP() << "RSS under AddressSanitizer includes its quarantine";
  EXPECT_LT(growth, 50 * 1024 * 1024) << growth << " bytes";
}

TEST(LazyExpansion, PointIsTheFullExpansionsPointBitForBit) {
  const ExperimentSpec spec = parse_spec_text(kMillionPoints).at(0);
  ASSERT_EQ(spec.axes, (std::vector<std::string>{"noise", "speed_fraction"}));
  for (const std::int64_t index :
       {std::int64_t{0}, std::int64_t{1}, std::int64_t{123'456}, std::int64_t{500'999},
        std::int64_t{999'998}, std::int64_t{999'999}}) {
    const SweepPoint point = spec.point(index);
    const double noise = old_logspace(0.001, 0.05, 1000, index / 1000);
    const double speed_fraction = old_linspace(0.5, 1.5, 1000, index % 1000);
    EXPECT_EQ(point.index, index);
    EXPECT_EQ(point.values, json({{"noise", noise}, {"speed_fraction", speed_fraction}})) << index;
    EXPECT_EQ(point.point.controller.speed_fraction, speed_fraction) << index;
    EXPECT_EQ(point.point.controller.noise.steer, noise) << index;
    EXPECT_EQ(point.point.controller.noise.hip, noise) << index;
    EXPECT_EQ(point.point.controller.noise.sensor, noise) << index;
  }
  EXPECT_EQ(spec.point(999'999).point.controller.speed_fraction, 1.5);  // the ends are exact
  EXPECT_EQ(spec.point(999'999).point.controller.noise.sensor, 0.05);
}

TEST(LazyExpansion, PointOutsideTheSweepIsAnOutOfRangeError) {
  const ExperimentSpec spec = parse_spec_text(kMillionPoints).at(0);
  EXPECT_THROW(spec.point(1'000'000), std::out_of_range);
  EXPECT_THROW(spec.point(-1), std::out_of_range);
  EXPECT_THROW(ExperimentSpec{}.point(0), std::out_of_range);
  EXPECT_EQ(ExperimentSpec{}.point_count(), 0);
}

TEST(LazyExpansion, CopiesShareTheAxesInsteadOfCopyingPoints) {
  const ExperimentSpec spec = parse_spec_text(kMillionPoints).at(0);
  const ExperimentSpec copy = spec;
  EXPECT_EQ(copy.expansion.get(), spec.expansion.get());
  EXPECT_EQ(copy.point(777).values, spec.point(777).values);
}

TEST(LazyExpansion, ValidationStillChecksEveryPointUpToTheLast) {
  // Only the second half of the sweep (sensory_delay 0.5 s at dt = 0.001: 250 intervals of
  // 2 dt, more than the 100 the delay lines hold) is invalid; the first invalid point is 500000.
  try {
    parse_spec_text(R"({"name": "m", "model": "sdp", "trials": 1, "duration": 1, "dt": 0.001,
        "sweep": [{"sensory_delay": [0.1, 0.5]}, {"speed_fraction": {"linspace": [0.5, 1.5, 500000]}}]})");
    FAIL() << "accepted";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 1u) << invalid.what();
    EXPECT_EQ(invalid.errors()[0].pointer, "/sweep/0/sensory_delay/1");
    EXPECT_NE(invalid.errors()[0].message.find("would span 250"), std::string::npos)
        << invalid.what();
  }
}

TEST(LazyExpansion, ListAxesAndZipKeepTheirOrder) {
  const ExperimentSpec spec =
      parse_spec_text(R"({"name": "m", "model": "sdp", "trials": 1, "combine": "zip",
      "sweep": {"speed_fraction": [1.1, 0.9, 1.0], "damping": ["critical", "literal", "critical"]}})")
          .at(0);
  ASSERT_EQ(spec.point_count(), 3);
  EXPECT_EQ(spec.point(0).values, json({{"damping", "critical"}, {"speed_fraction", 1.1}}));
  EXPECT_EQ(spec.point(1).values, json({{"damping", "literal"}, {"speed_fraction", 0.9}}));
  EXPECT_EQ(spec.point(2).point.model.joints.damping, core::DampingConvention::critical);
  EXPECT_EQ(spec.point(2).point.controller.speed_fraction, 1.0);
}

}  // namespace
}  // namespace bikeofc::spec
