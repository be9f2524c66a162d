// The protocol library in one process: messages survive the wire bit for bit, malformed
// ones are dropped and reported, jobs reach only the worker whose partition they are in.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

#include "bikeofc/protocol/endpoints.hpp"
#include "runner_harness.hpp"

namespace bikeofc::protocol {
namespace {

template <class Message>
std::vector<Received<Message>> take_within(
    const Reader<Message>& reader, std::size_t count,
    std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
  std::vector<Received<Message>> all;
  testing::wait_until(
      [&] {
        for (auto& received : reader.take()) all.push_back(std::move(received));
        return all.size() >= count;
      },
      timeout);
  return all;
}

class ProtocolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("CYCLONEDDS_URI", (std::string("file://") + BIKEOFC_TEST_DDS_CONFIG).c_str(), 1);
  }
  testing::DomainLease domain_{::testing::UnitTest::GetInstance()->current_test_info()->name()};
  /// This test's deployment: its own domain, the loopback configuration (set in SetUp).
  Deployment deployment() const {
    return resolve_deployment({.name = "protocol-test", .domain = domain_.id()});
  }
};

TEST_F(ProtocolTest, JobResultArrivesBitForBit) {
  Participant sender(deployment()), receiver(deployment());
  Reader<JobResult> reader(receiver);
  Writer<JobResult> writer(sender);
  ASSERT_TRUE(
      testing::wait_until([&] { return writer.matched_readers() > 0; }, std::chrono::seconds(5)));
  JobResult result;
  result.worker_id = "w";
  result.coordinator_id = "c";
  result.assignment_id = 42;
  result.work = TrialRange{10, 2};
  result.ok = true;
  auto& trials = result.outcome.emplace<std::vector<TrialOutcome>>();
  for (int i = 0; i < 2; ++i) {
    TrialOutcome outcome;
    outcome.trial = 10 + i;
    if (i == 1) outcome.result.skid_time = std::nextafter(1.0, 2.0);
    outcome.result.rms_cog_lean = std::numeric_limits<double>::denorm_min();
    outcome.result.max_curvature = std::numeric_limits<double>::quiet_NaN();
    outcome.result.intervals = 250;
    trials.push_back(outcome);
  }
  writer.write(result);
  const auto received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  ASSERT_TRUE(received[0].message);
  const JobResult& got = *received[0].message;
  const auto* got_trials = std::get_if<std::vector<TrialOutcome>>(&got.outcome);
  ASSERT_TRUE(got_trials);
  ASSERT_EQ(got_trials->size(), 2u);
  EXPECT_FALSE((*got_trials)[0].result.skid_time.has_value());
  EXPECT_EQ((*got_trials)[1].result.skid_time, std::nextafter(1.0, 2.0));
  EXPECT_EQ((*got_trials)[0].result.rms_cog_lean, std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::isnan((*got_trials)[0].result.max_curvature));
  EXPECT_EQ((*got_trials)[1].trial, 11);
  EXPECT_EQ(got.work, JobWork(TrialRange{10, 2}));
}

TEST_F(ProtocolTest, StabilityResultRoundTripsWithAndWithoutItsContinuousPart) {
  Participant sender(deployment()), receiver(deployment());
  Reader<JobResult> reader(receiver);
  Writer<JobResult> writer(sender);
  ASSERT_TRUE(
      testing::wait_until([&] { return writer.matched_readers() > 0; }, std::chrono::seconds(5)));
  for (const bool continuous : {true, false}) {
    JobResult result;
    result.worker_id = "w";
    result.work = PointAnalysis{};
    result.ok = true;
    StabilityOutcome analysis;
    analysis.stability.sampled = {std::nextafter(1.0, 0.0), true, 3, 4, 0.02, 84};
    if (continuous) {
      analysis.stability.continuous =
          core::ContinuousStability{.spectral_abscissa = -1.0 / 7.0,
                                    .rightmost_frequency = 6.5,
                                    .stable = true,
                                    .residual = std::numeric_limits<double>::denorm_min()};
    }
    analysis.run_seconds = 0.125;
    result.outcome = analysis;
    writer.write(result);
    const auto received = take_within(reader, 1);
    ASSERT_EQ(received.size(), 1u);
    ASSERT_TRUE(received[0].message) << received[0].malformed;
    const auto* got = std::get_if<StabilityOutcome>(&received[0].message->outcome);
    ASSERT_TRUE(got);
    EXPECT_EQ(received[0].message->work, JobWork{PointAnalysis{}});
    EXPECT_EQ(got->stability.sampled.spectral_radius, std::nextafter(1.0, 0.0));
    EXPECT_TRUE(got->stability.sampled.stable);
    EXPECT_EQ(got->stability.sampled.dimension, 84);
    EXPECT_EQ(got->stability.sampled.control_interval, 0.02);
    EXPECT_EQ(got->run_seconds, 0.125);
    ASSERT_EQ(got->stability.continuous.has_value(), continuous);
    if (continuous) {
      EXPECT_EQ(got->stability.continuous->spectral_abscissa, -1.0 / 7.0);
      EXPECT_EQ(got->stability.continuous->rightmost_frequency, 6.5);
      EXPECT_TRUE(got->stability.continuous->stable);
      EXPECT_EQ(got->stability.continuous->residual, std::numeric_limits<double>::denorm_min());
    }
  }
}

// A summarized trial job's blocks arrive bit for bit; blocks that do not tile the range, or
// whose bitmaps disagree with their counts, are malformed.
TEST_F(ProtocolTest, SummaryBlocksArriveBitForBitAndMisshapenOnesAreMalformed) {
  Participant sender(deployment()), receiver(deployment());
  Reader<JobResult> reader(receiver);
  Writer<JobResult> writer(sender);
  ASSERT_TRUE(
      testing::wait_until([&] { return writer.matched_readers() > 0; }, std::chrono::seconds(5)));
  std::vector<core::TrialResult> trials(100);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    trials[i].skid = i % 7 == 3;
    trials[i].fell = i == 66;
    trials[i].skid = trials[i].skid || trials[i].fell;
    if (trials[i].skid) trials[i].skid_time = 0.02 * static_cast<double>(i + 1);
    trials[i].rms_cog_lean = 0.01 + 1e-3 * std::sin(static_cast<double>(i));
    trials[i].max_curvature = std::nextafter(0.1, 1.0);
    trials[i].intervals = 3000;
  }
  const std::vector<double> seconds(trials.size(), 1.0 / 3.0);
  JobResult result;
  result.worker_id = "w";
  result.coordinator_id = "c";
  result.work = TrialRange{128, 100, true};
  result.ok = true;
  result.outcome = core::summarize_trials(128, trials, seconds);
  writer.write(result);
  auto received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  ASSERT_TRUE(received[0].message) << received[0].malformed;
  EXPECT_EQ(received[0].message->work, JobWork(TrialRange{128, 100, true}));
  const auto* blocks =
      std::get_if<std::vector<core::TrialBlockSummary>>(&received[0].message->outcome);
  ASSERT_TRUE(blocks);
  EXPECT_EQ(*blocks, std::get<std::vector<core::TrialBlockSummary>>(result.outcome));
  ASSERT_EQ(blocks->size(), 2u);  // 128..191, 192..227
  // A block's count that disagrees with its bitmap.
  auto forged = std::get<std::vector<core::TrialBlockSummary>>(result.outcome);
  ++forged[1].skids;
  result.outcome = forged;
  writer.write(result);
  received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_FALSE(received[0].message);
  EXPECT_NE(received[0].malformed.find("disagree"), std::string::npos) << received[0].malformed;
  // Blocks that leave trials out.
  forged = core::summarize_trials(128, trials, seconds);
  forged.pop_back();
  result.outcome = forged;
  writer.write(result);
  received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_FALSE(received[0].message);
  EXPECT_NE(received[0].malformed.find("blocks end at trial 192"), std::string::npos)
      << received[0].malformed;
  // Trials one by one for a summarized range, and blocks for a plain one.
  result.outcome = std::vector<TrialOutcome>(100);
  writer.write(result);
  result.work = TrialRange{128, 100};
  result.outcome = core::summarize_trials(128, trials, seconds);
  writer.write(result);
  received = take_within(reader, 2);
  ASSERT_EQ(received.size(), 2u);
  EXPECT_FALSE(received[0].message);
  EXPECT_FALSE(received[1].message);
}

TEST_F(ProtocolTest, InconsistentResultIsReportedAsMalformed) {
  Participant sender(deployment()), receiver(deployment());
  Reader<JobResult> reader(receiver);
  Writer<JobResult> writer(sender);
  ASSERT_TRUE(
      testing::wait_until([&] { return writer.matched_readers() > 0; }, std::chrono::seconds(5)));
  JobResult result;
  result.ok = true;
  result.work = TrialRange{0, 3};  // but no trials
  writer.write(result);
  auto received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_FALSE(received[0].message);
  EXPECT_NE(received[0].malformed.find("count 3"), std::string::npos) << received[0].malformed;
  // An analysis's outcome for a trial job, and trials for an analysis, are refused.
  result.outcome = StabilityOutcome{};
  writer.write(result);
  received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_FALSE(received[0].message);
  EXPECT_NE(received[0].malformed.find("stability outcome of a trial job"), std::string::npos)
      << received[0].malformed;
  result.work = PointAnalysis{};
  result.outcome = std::vector<TrialOutcome>(1);
  writer.write(result);
  received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_FALSE(received[0].message);
  EXPECT_NE(received[0].malformed.find("trials for an analysis"), std::string::npos)
      << received[0].malformed;
  result.ok = false;  // nor has a failed analysis trials
  writer.write(result);
  received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_FALSE(received[0].message);
  EXPECT_NE(received[0].malformed.find("failed result with 1 trials for an analysis"),
            std::string::npos)
      << received[0].malformed;
}

// A stability job carries the analysis of its point and no trial range: under protocol 4 it
// travelled as "trials 0+1".
TEST_F(ProtocolTest, StabilityJobRoundTripsWithoutATrialRange) {
  Participant coordinator(deployment()), worker(deployment());
  Reader<JobAssignment> reader(worker, partition_for_worker("a"));
  Writer<JobAssignment> writer(coordinator, partition_for_worker("a"));
  ASSERT_TRUE(
      testing::wait_until([&] { return writer.matched_readers() > 0; }, std::chrono::seconds(5)));
  for (const JobWork& work : {JobWork{PointAnalysis{}}, JobWork{TrialRange{40, 7}}}) {
    JobAssignment job;
    job.worker_id = "a";
    job.slot = 1;
    job.assignment_id = 9;
    job.experiment_id = 3;
    job.point = 12;
    job.seed = 5;
    job.work = work;
    job.point_json = "{}";
    writer.write(job);
    const auto received = take_within(reader, 1);
    ASSERT_EQ(received.size(), 1u);
    ASSERT_TRUE(received[0].message) << received[0].malformed;
    const JobAssignment& got = *received[0].message;
    EXPECT_EQ(got.work, work);
    EXPECT_EQ(kind_of(got.work), kind_of(work));
    EXPECT_EQ(got.point, 12);
    EXPECT_EQ(got.experiment_id, 3);
  }
  EXPECT_EQ(result_count(JobWork{PointAnalysis{}}), 1);
  EXPECT_EQ(to_string(JobWork{PointAnalysis{}}), "analysis");
  EXPECT_EQ(to_string(JobWork{TrialRange{40, 7}}), "trials 40+7");
  // A trial range must hold trials.
  JobAssignment empty;
  empty.worker_id = "a";
  empty.work = TrialRange{0, 0};
  writer.write(empty);
  const auto refused = take_within(reader, 1);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_FALSE(refused[0].message);
  EXPECT_NE(refused[0].malformed.find("count = 0"), std::string::npos) << refused[0].malformed;
}

TEST_F(ProtocolTest, JobsReachOnlyTheWorkerOfTheirPartition) {
  Participant coordinator(deployment()), worker_a(deployment()), worker_b(deployment());
  Reader<JobAssignment> reader_a(worker_a, partition_for_worker("a"));
  Reader<JobAssignment> reader_b(worker_b, partition_for_worker("b"));
  Writer<JobAssignment> to_a(coordinator, partition_for_worker("a"));
  ASSERT_TRUE(
      testing::wait_until([&] { return to_a.matched_readers() > 0; }, std::chrono::seconds(5)));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(to_a.matched_readers(), 1);
  JobAssignment job;
  job.worker_id = "a";
  job.work = TrialRange{0, 1};
  to_a.write(job);
  EXPECT_EQ(take_within(reader_a, 1).size(), 1u);
  EXPECT_TRUE(take_within(reader_b, 1, std::chrono::milliseconds(300)).empty());
}

TEST_F(ProtocolTest, WorkerDeathEndsItsStatusInstanceWithinTheLease) {
  Participant coordinator(deployment());
  Reader<WorkerStatus> reader(coordinator);
  auto worker = std::make_unique<Participant>(deployment());
  Writer<WorkerStatus> writer(*worker);
  ASSERT_TRUE(
      testing::wait_until([&] { return writer.matched_readers() > 0; }, std::chrono::seconds(5)));
  WorkerStatus status;
  status.worker_id = "w1";
  status.slots = 1;
  writer.write(status);
  ASSERT_EQ(take_within(reader, 1).size(), 1u);
  // A clean exit (dds_delete) is seen at once; a SIGKILL after the lease (runner_test).
  const auto start = std::chrono::steady_clock::now();
  worker.reset();
  const auto received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_FALSE(received[0].alive);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

}  // namespace
}  // namespace bikeofc::protocol
