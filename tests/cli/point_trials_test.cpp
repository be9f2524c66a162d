// `bikeofc trial` and Python's bikeofc.trial run a point's trials through run_point_trials:
// each trial bit for bit core::run_trial's (the scalar reference), whatever the thread count
// and the batch that a trial falls in (129 trials: two whole batches of 64 and a lone one).

#include "point_trials.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <optional>
#include <vector>

#include "bikeofc/core/record_fields.hpp"
#include "bikeofc/core/trial.hpp"

namespace bikeofc::cli {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
std::uint64_t bits(std::int32_t v) { return static_cast<std::uint64_t>(v); }
std::uint64_t bits(bool v) { return v ? 1 : 0; }
std::uint64_t bits(const std::optional<double>& v) { return v ? bits(*v) : ~std::uint64_t{0}; }

// Every field of TrialResult (its field list), bit for bit: -0 differs from +0.
void expect_same_bits(const core::TrialResult& a, const core::TrialResult& b, std::size_t trial) {
  core::for_each_field<core::TrialResult>([&](const auto& field) {
    EXPECT_EQ(bits(a.*field.member), bits(b.*field.member)) << field.name << " of trial " << trial;
  });
}

TEST(PointTrials, EqualTheScalarTrialWhateverTheThreads) {
  core::PointSpec spec;
  spec.trial.duration = 10.0;  // at this noise about a third skid: both kinds of ending
  spec.controller.noise = core::NoiseAmplitudes::uniform(0.1);
  const core::PreparedPoint point = core::prepare_point(spec);
  constexpr std::int64_t kTrials = 129;
  const auto one = run_point_trials(point, 7, 3, kTrials, 1);
  const auto three = run_point_trials(point, 7, 3, kTrials, 3);
  ASSERT_EQ(one.size(), static_cast<std::size_t>(kTrials));
  ASSERT_EQ(three.size(), one.size());
  std::int64_t skids = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    const core::TrialResult scalar = core::run_trial(point, {7, 3, i});
    expect_same_bits(one[i], scalar, i);
    expect_same_bits(three[i], scalar, i);
    skids += scalar.skid ? 1 : 0;
  }
  EXPECT_GT(skids, 0) << "no trial skidded: the early ending goes untested";
  EXPECT_LT(skids, kTrials) << "every trial skidded: the full length goes untested";
}

TEST(PointTrials, NoTrialsIsAnEmptyResult) {
  const core::PreparedPoint point = core::prepare_point(core::PointSpec{});
  EXPECT_TRUE(run_point_trials(point, 1, 0, 0, 4).empty());
}

}  // namespace
}  // namespace bikeofc::cli
