// Results on their way to the store: batching, and what a failing store does to them; and
// the plausibility checks every result passes before it may be stored.

#include "bikeofc/coordinator/result_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "bikeofc/coordinator/result_checks.hpp"

namespace bikeofc::coordinator {
namespace {

using namespace std::chrono_literals;

class ScriptedSink final : public ResultSink {
 public:
  std::int64_t store_trials(std::span<const storage::StoredTrial> rows) override {
    if (fail) throw std::runtime_error("the disk holding test.db is full");
    stored.insert(stored.end(), rows.begin(), rows.end());
    return static_cast<std::int64_t>(rows.size());
  }
  std::int64_t store_stability(std::span<const storage::StoredStability> rows) override {
    return static_cast<std::int64_t>(rows.size());
  }
  std::int64_t store_blocks(std::span<const storage::StoredTrialBlock> rows) override {
    if (fail) throw std::runtime_error("the disk holding test.db is full");
    std::int64_t trials = 0;
    for (const auto& row : rows) trials += row.block.trials;
    return trials;
  }
  bool fail = false;
  std::vector<storage::StoredTrial> stored;
};

std::vector<storage::StoredTrial> rows(std::int64_t experiment, int count) {
  std::vector<storage::StoredTrial> result(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    result[static_cast<std::size_t>(i)].experiment_id = experiment;
    result[static_cast<std::size_t>(i)].trial = i;
  }
  return result;
}

// The rows of a flush are written over by the next ones (their strings keep their memory),
// and a flush stores exactly the rows filled in since the last one, of each experiment.
TEST(ResultBuffer, SlotsOfEarlierFlushesAreReusedAndOnlyTheFilledOnesStored) {
  ScriptedSink sink;
  ResultBuffer buffer(sink, 0.05, 1000);
  const auto now = ResultBuffer::Clock::now();
  const std::string worker(40, 'w');  // longer than any short-string buffer
  const auto fill = [&](std::span<storage::StoredTrial> slots, std::int64_t experiment,
                        std::int64_t first) {
    for (std::size_t i = 0; i < slots.size(); ++i) {
      slots[i].experiment_id = experiment;
      slots[i].trial = first + static_cast<std::int64_t>(i);
      slots[i].worker = worker;
    }
  };
  fill(buffer.add_trial_slots(1, 8, now), 1, 0);
  fill(buffer.add_trial_slots(1, 4, now), 1, 8);
  ASSERT_EQ(buffer.waiting(1), 12u);
  ASSERT_EQ(buffer.flush().at(0).stored, 12);
  ASSERT_EQ(sink.stored.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(sink.stored[i].trial, static_cast<int>(i));
  // The next experiment's rows are the same objects: the worker string is not made anew.
  const std::span<storage::StoredTrial> again = buffer.add_trial_slots(2, 5, now);
  EXPECT_EQ(again[0].worker, worker);  // not yet written over: the old row
  const char* memory = again[0].worker.data();
  fill(again, 2, 100);
  EXPECT_EQ(again[0].worker.data(), memory);
  sink.stored.clear();
  const auto flushed = buffer.flush();
  ASSERT_EQ(flushed.size(), 1u);
  EXPECT_EQ(flushed[0].experiment_id, 2);
  EXPECT_EQ(flushed[0].attempted, 5);
  ASSERT_EQ(sink.stored.size(), 5u);
  EXPECT_EQ(sink.stored[4].trial, 104);
  EXPECT_EQ(sink.stored[4].experiment_id, 2);
}

TEST(ResultBuffer, FlushesWhenOldEnoughOrFullEnough) {
  ScriptedSink sink;
  ResultBuffer buffer(sink, 0.05, 100);
  const auto start = ResultBuffer::Clock::now();
  buffer.add_trials(1, rows(1, 10), start);
  EXPECT_FALSE(buffer.due(start + 10ms));
  EXPECT_TRUE(buffer.due(start + 60ms));
  buffer.add_trials(1, rows(1, 90), start);
  EXPECT_TRUE(buffer.due(start));
  const auto flushed = buffer.flush();
  ASSERT_EQ(flushed.size(), 1u);
  EXPECT_EQ(flushed[0].stored, 100);
  EXPECT_FALSE(flushed[0].failure);
  EXPECT_EQ(buffer.waiting(), 0u);
}

TEST(ResultBuffer, AFailedFlushReportsTheStoresMessagePerExperimentAndKeepsNothing) {
  ScriptedSink sink;
  ResultBuffer buffer(sink, 0.05, 100);
  const auto now = ResultBuffer::Clock::now();
  buffer.add_trials(1, rows(1, 5), now);
  buffer.add_trials(2, rows(2, 7), now);
  sink.fail = true;
  const auto flushed = buffer.flush();
  ASSERT_EQ(flushed.size(), 2u);
  for (const FlushResult& result : flushed) {
    ASSERT_TRUE(result.failure);
    EXPECT_NE(result.failure->find("full"), std::string::npos);
    EXPECT_EQ(result.stored, 0);
  }
  EXPECT_EQ(flushed[1].attempted, 7);
  EXPECT_EQ(buffer.waiting(), 0u) << "rows never stored are recomputed on resume, not held";
  sink.fail = false;
  buffer.add_trials(1, rows(1, 3), now);
  EXPECT_EQ(buffer.flush().at(0).stored, 3);
}

TEST(ResultBuffer, DiscardDropsOneExperimentsRows) {
  ScriptedSink sink;
  ResultBuffer buffer(sink, 0.05, 100);
  const auto now = ResultBuffer::Clock::now();
  buffer.add_trials(1, rows(1, 5), now);
  buffer.add_trials(2, rows(2, 7), now);
  buffer.discard(1);
  EXPECT_EQ(buffer.waiting(1), 0u);
  EXPECT_EQ(buffer.waiting(), 7u);
  buffer.flush();
  EXPECT_EQ(sink.stored.size(), 7u);
}

// ---- plausibility ----

core::PointSpec point() {
  core::PointSpec spec;
  spec.trial.duration = 1.0;  // 50 intervals of 0.02 s
  spec.trial.dt = 0.01;
  return spec;
}

protocol::TrialOutcome steady_trial() {
  protocol::TrialOutcome outcome;
  outcome.result.intervals = 50;
  outcome.result.rms_cog_lean = 0.01;
  outcome.result.max_curvature = 0.1;
  outcome.result.rms_steer = 0.01;
  outcome.run_seconds = 0.001;
  return outcome;
}

TEST(ResultChecks, ARealTrialPasses) {
  EXPECT_FALSE(implausible_trial(steady_trial(), point()));
  protocol::TrialOutcome skid = steady_trial();
  skid.result.skid = true;
  skid.result.intervals = 20;
  skid.result.skid_time = 0.4;
  skid.result.max_curvature = 0.5;
  EXPECT_FALSE(implausible_trial(skid, point()));
  skid.result.fell = true;
  skid.result.rms_cog_lean = 50.0;  // a fall may end anywhere
  EXPECT_FALSE(implausible_trial(skid, point()));
}

TEST(ResultChecks, ForgedOrCorruptedTrialsAreRefusedNamingTheField) {
  auto refused = [](auto change) {
    protocol::TrialOutcome outcome = steady_trial();
    change(outcome.result);
    return implausible_trial(outcome, point()).value_or("");
  };
  EXPECT_NE(refused([](auto& r) { r.rms_cog_lean = 42.0; }).find("rms_cog_lean"),
            std::string::npos);
  EXPECT_NE(refused([](auto& r) { r.rms_cog_lean = NAN; }).find("rms_cog_lean"), std::string::npos);
  EXPECT_NE(refused([](auto& r) { r.max_curvature = INFINITY; }).find("max_curvature"),
            std::string::npos);
  EXPECT_NE(refused([](auto& r) { r.max_curvature = 0.5; }).find("max_curvature"),
            std::string::npos);
  EXPECT_NE(refused([](auto& r) { r.rms_steer = -1; }).find("rms_steer"), std::string::npos);
  EXPECT_NE(refused([](auto& r) { r.intervals = 51; }).find("intervals"), std::string::npos);
  EXPECT_NE(refused([](auto& r) { r.intervals = 10; }).find("intervals"), std::string::npos);
  EXPECT_NE(refused([](auto& r) { r.fell = true; }).find("fell"), std::string::npos);
  EXPECT_NE(refused([](auto& r) { r.skid_time = 0.3; }).find("skid_time"), std::string::npos);
  EXPECT_NE(refused([](auto& r) {
              r.skid = true;
              r.intervals = 20;
            }).find("skid_time absent"),
            std::string::npos);
  EXPECT_NE(refused([](auto& r) {
              r.skid = true;
              r.intervals = 20;
              r.skid_time = 0.9;
            }).find("skid_time"),
            std::string::npos);
}

TEST(ResultChecks, TheBalanceMetricIsPresentExactlyOnTheBikebot) {
  core::PointSpec bikebot = point();
  bikebot.model.kind = core::ModelKind::bikebot;
  bikebot.controller.set_kind(core::ControllerKind::pd_delay);
  protocol::TrialOutcome outcome = steady_trial();
  EXPECT_NE(implausible_trial(outcome, bikebot).value_or("").find("balance_metric absent"),
            std::string::npos);
  outcome.result.balance_metric = 21.5;
  EXPECT_FALSE(implausible_trial(outcome, bikebot));
  EXPECT_NE(implausible_trial(outcome, point()).value_or("").find("balance_metric present"),
            std::string::npos);
  for (const double forged : {-1.0, double(NAN), double(INFINITY)}) {
    outcome.result.balance_metric = forged;
    EXPECT_NE(implausible_trial(outcome, bikebot).value_or("").find("balance_metric"),
              std::string::npos);
  }
}

TEST(ResultBuffer, BlocksAreFlushedAsRowsAndCountedAsTheirTrials) {
  ScriptedSink sink;
  ResultBuffer buffer(sink, 0.05, 3);
  const auto now = ResultBuffer::Clock::now();
  std::vector<storage::StoredTrialBlock> blocks(2);
  blocks[0].block.trials = 64;
  blocks[1].block.trials = 22;
  buffer.add_blocks(4, blocks, now);
  EXPECT_EQ(buffer.waiting(4), 2u);  // rows, not trials: what a flush costs
  EXPECT_FALSE(buffer.due(now));
  buffer.add_blocks(4, {blocks[0]}, now);
  EXPECT_TRUE(buffer.due(now));
  const auto flushed = buffer.flush();
  ASSERT_EQ(flushed.size(), 1u);
  EXPECT_EQ(flushed[0].stored, 150);  // results: trials
  EXPECT_EQ(flushed[0].attempted, 3);
  sink.fail = true;
  buffer.add_blocks(4, blocks, now);
  const auto failed = buffer.flush();
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_TRUE(failed[0].failure);
  EXPECT_EQ(buffer.waiting(), 0u);
}

// A block summarising real-looking trials of point(): some steady, some skidded, one fall.
core::TrialBlockSummary real_block() {
  std::vector<core::TrialResult> trials;
  for (int i = 0; i < 10; ++i) {
    core::TrialResult r = steady_trial().result;
    r.rms_cog_lean = 0.01 + 0.001 * i;
    if (i % 4 == 1) {
      r.skid = true;
      r.intervals = 20;
      r.skid_time = 0.4;
      r.max_curvature = 0.5;
      r.fell = i == 5;
    }
    trials.push_back(r);
  }
  return core::summarize_trials(0, trials, std::vector<double>(trials.size(), 0.001)).at(0);
}

TEST(ResultChecks, ASummaryOfRealTrialsPassesAndForgedOnesAreRefusedNamingTheMeasure) {
  EXPECT_FALSE(implausible_block(real_block(), point()))
      << *implausible_block(real_block(), point());
  auto refused = [](auto change) {
    core::TrialBlockSummary block = real_block();
    change(block);
    return implausible_block(block, point()).value_or("");
  };
  // Counts that do not match the measure's set, a mean outside its range, NaN, a negative or
  // impossible spread, a steady maximum above the skid threshold, a skid time past the end.
  EXPECT_NE(refused([](auto& b) { ++b.rms_cog_lean.count; }).find("rms_cog_lean count"),
            std::string::npos);
  EXPECT_NE(refused([](auto& b) { b.max_curvature.mean = 1.0; }).find("max_curvature"),
            std::string::npos);
  EXPECT_NE(refused([](auto& b) { b.rms_steer.m2 = NAN; }).find("rms_steer"), std::string::npos);
  EXPECT_NE(refused([](auto& b) { b.rms_cog_lean.m2 = -1e-9; }).find("m2"), std::string::npos);
  EXPECT_NE(refused([](auto& b) { b.rms_cog_lean.m2 = 1.0; }).find("m2"), std::string::npos);
  EXPECT_NE(refused([](auto& b) { b.max_curvature.max = 0.5; }).find("max_curvature"),
            std::string::npos);
  EXPECT_NE(refused([](auto& b) { b.skid_time.max = 5.0; }).find("skid_time"), std::string::npos);
  EXPECT_NE(refused([](auto& b) { b.balance_metric.add(3.0); }).find("balance_metric"),
            std::string::npos);
  EXPECT_NE(refused([](auto& b) { b.run_seconds = -1.0; }).find("run_seconds"), std::string::npos);
}

TEST(ResultChecks, StabilityOutcomesMustBeFiniteAndOfThePointsInterval) {
  protocol::StabilityOutcome outcome;
  outcome.stability.sampled.spectral_radius = 0.9;
  outcome.stability.sampled.dimension = 6;
  outcome.stability.sampled.control_interval = 0.02;
  EXPECT_FALSE(implausible_stability(outcome, point()));
  outcome.stability.sampled.control_interval = 0.04;
  EXPECT_TRUE(implausible_stability(outcome, point()));
  outcome.stability.sampled.control_interval = 0.02;
  outcome.stability.sampled.spectral_radius = NAN;
  EXPECT_TRUE(implausible_stability(outcome, point()));
  outcome.stability.sampled.spectral_radius = 0.9;
  outcome.stability.continuous =
      core::ContinuousStability{.spectral_abscissa = -0.5, .rightmost_frequency = 2.0};
  EXPECT_FALSE(implausible_stability(outcome, point()));
  outcome.stability.continuous->rightmost_frequency = -1.0;
  EXPECT_NE(implausible_stability(outcome, point()).value_or("").find("rightmost_frequency"),
            std::string::npos);
}

}  // namespace
}  // namespace bikeofc::coordinator
