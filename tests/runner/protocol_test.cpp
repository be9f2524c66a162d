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
  result.first_trial = 10;
  result.count = 2;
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
    result.count = 1;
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

TEST_F(ProtocolTest, InconsistentResultIsReportedAsMalformed) {
  Participant sender(deployment()), receiver(deployment());
  Reader<JobResult> reader(receiver);
  Writer<JobResult> writer(sender);
  ASSERT_TRUE(
      testing::wait_until([&] { return writer.matched_readers() > 0; }, std::chrono::seconds(5)));
  JobResult result;
  result.ok = true;
  result.count = 3;  // but no trials
  writer.write(result);
  const auto received = take_within(reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_FALSE(received[0].message);
  EXPECT_NE(received[0].malformed.find("count 3"), std::string::npos) << received[0].malformed;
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
  job.count = 1;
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
