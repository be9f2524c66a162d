// The coordinator's scheduling without DDS: placement, who may settle a job, deadlines,
// quarantine, retries and lost workers.

#include "bikeofc/coordinator/job_scheduler.hpp"

#include <gtest/gtest.h>

namespace bikeofc::coordinator {
namespace {

using namespace std::chrono_literals;

constexpr std::uint64_t alice_sender = 11;
constexpr std::uint64_t bob_sender = 22;

const auto always = [](const std::string&) { return true; };

std::vector<Job> jobs_of(std::int64_t experiment, int count, std::int32_t trials = 10) {
  std::vector<Job> jobs;
  for (int i = 0; i < count; ++i) jobs.push_back({experiment, i, protocol::TrialRange{0, trials}});
  return jobs;
}

ResultClaim claim_for(const Placement& placement, std::uint64_t sender) {
  return {placement.assignment_id, placement.nonce, placement.worker_id, sender, placement.job};
}

SchedulerOptions options(double floor = 10.0, int quarantine_after = 2, int attempts = 3) {
  SchedulerOptions result;
  result.max_attempts = attempts;
  result.deadlines.floor_seconds = floor;
  result.deadlines.cap_seconds = 100.0;
  result.deadlines.safety_factor = 4.0;
  result.deadlines.quarantine_after = quarantine_after;
  return result;
}

TEST(JobScheduler, PlacesOneJobPerFreeSlotWithDistinctNonces) {
  JobScheduler scheduler(options(), 1);
  scheduler.add_worker("alice", "a:1", 2, alice_sender);
  scheduler.enqueue(jobs_of(1, 5), 1e-3);
  const auto now = SchedulerClock::now();
  const auto placed = scheduler.place(now, always);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_NE(placed[0].slot, placed[1].slot);
  EXPECT_NE(placed[0].nonce, placed[1].nonce);
  EXPECT_NE(placed[0].assignment_id, placed[1].assignment_id);
  EXPECT_EQ(scheduler.queued(), 3u);
  EXPECT_TRUE(scheduler.place(now, always).empty()) << "no slot is free";
}

TEST(JobScheduler, AcceptsAResultOnlyFromTheAssignedParticipantWithItsNonce) {
  JobScheduler scheduler(options(), 2);
  scheduler.add_worker("alice", "a:1", 1, alice_sender);
  scheduler.add_worker("bob", "b:1", 1, bob_sender);
  scheduler.enqueue(jobs_of(1, 2), 1e-3);
  const auto placed = scheduler.place(SchedulerClock::now(), always);
  ASSERT_EQ(placed.size(), 2u);
  const Placement& to_alice = placed[0].worker_id == "alice" ? placed[0] : placed[1];
  ScheduledJob settled;

  ResultClaim forged = claim_for(to_alice, bob_sender);  // bob claims alice's job
  EXPECT_EQ(scheduler.settle(forged, settled), Verdict::wrong_worker);
  forged = claim_for(to_alice, alice_sender);
  forged.worker_id = "bob";
  EXPECT_EQ(scheduler.settle(forged, settled), Verdict::wrong_worker);
  forged = claim_for(to_alice, alice_sender);
  forged.nonce ^= 1;
  EXPECT_EQ(scheduler.settle(forged, settled), Verdict::wrong_nonce);
  forged = claim_for(to_alice, alice_sender);
  forged.job.work = protocol::TrialRange{1, 10};
  EXPECT_EQ(scheduler.settle(forged, settled), Verdict::mismatched_job);
  forged = claim_for(to_alice, alice_sender);
  forged.assignment_id += 1000;
  EXPECT_EQ(scheduler.settle(forged, settled), Verdict::unknown);

  // None of those changed anything: the real result is still accepted, once.
  EXPECT_EQ(scheduler.outstanding_jobs(1), 2);
  EXPECT_EQ(scheduler.settle(claim_for(to_alice, alice_sender), settled), Verdict::accepted);
  EXPECT_EQ(settled.job.point, to_alice.job.point);
  EXPECT_EQ(scheduler.settle(claim_for(to_alice, alice_sender), settled), Verdict::unknown);
  EXPECT_EQ(scheduler.outstanding_jobs(1), 1);
}

TEST(JobScheduler, AJobWithoutProgressIsRequeuedAtItsDeadlineAndItsSlotStaysBlocked) {
  JobScheduler scheduler(options(10.0, 3), 3);
  scheduler.add_worker("alice", "a:1", 1, alice_sender);
  scheduler.enqueue(jobs_of(1, 1), 1e-3);  // expected 10 ms: the floor decides
  const auto start = SchedulerClock::now();
  const auto placed = scheduler.place(start, always);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_TRUE(scheduler.expire(start + 9s).empty());
  const auto expired = scheduler.expire(start + 11s);
  ASSERT_EQ(expired.size(), 1u);
  EXPECT_FALSE(expired[0].quarantined);
  EXPECT_FALSE(expired[0].given_up);
  EXPECT_EQ(scheduler.queued(), 1u);
  EXPECT_EQ(scheduler.blocked_slots(), 1);
  EXPECT_TRUE(scheduler.place(start + 11s, always).empty()) << "the hung slot gets no new job";

  // The late result is refused, but frees the slot.
  ScheduledJob settled;
  EXPECT_EQ(scheduler.settle(claim_for(placed[0], alice_sender), settled), Verdict::unknown);
  EXPECT_EQ(scheduler.blocked_slots(), 0);
  EXPECT_EQ(scheduler.place(start + 12s, always).size(), 1u);
}

TEST(JobScheduler, ProgressExtendsTheDeadline) {
  JobScheduler scheduler(options(10.0), 4);
  scheduler.add_worker("alice", "a:1", 1, alice_sender);
  scheduler.enqueue(jobs_of(1, 1, 100), 1e-3);
  const auto start = SchedulerClock::now();
  const auto placed = scheduler.place(start, always);
  for (int second = 8; second <= 40; second += 8) {
    scheduler.report_progress("alice", {{0, placed[0].assignment_id, second}},
                              start + std::chrono::seconds(second));
    EXPECT_TRUE(scheduler.expire(start + std::chrono::seconds(second + 1)).empty()) << second;
  }
  // Progress stops at 40 s: the job expires one allowance (the floor) later.
  EXPECT_TRUE(scheduler.expire(start + 49s).empty());
  EXPECT_EQ(scheduler.expire(start + 51s).size(), 1u);
}

TEST(JobScheduler, RepeatedProgressWithTheSameCountDoesNotExtendTheDeadline) {
  JobScheduler scheduler(options(10.0), 5);
  scheduler.add_worker("alice", "a:1", 1, alice_sender);
  scheduler.enqueue(jobs_of(1, 1, 100), 1e-3);
  const auto start = SchedulerClock::now();
  const auto placed = scheduler.place(start, always);
  scheduler.report_progress("alice", {{0, placed[0].assignment_id, 3}}, start + 2s);
  for (int second = 4; second < 20; second += 2) {
    scheduler.report_progress("alice", {{0, placed[0].assignment_id, 3}},
                              start + std::chrono::seconds(second));
  }
  EXPECT_EQ(scheduler.expire(start + 13s).size(), 1u);
}

TEST(JobScheduler, MeasuredTrialTimesSetTheAllowanceAboveTheFloor) {
  JobScheduler scheduler(options(10.0), 6);
  scheduler.add_worker("alice", "a:1", 1, alice_sender);
  scheduler.record_result_seconds(1, 0, 1.0);  // this point takes 1 s per trial
  scheduler.enqueue(jobs_of(1, 1, 10), 1e-3);  // 10 trials: 4 x 10 s = 40 s allowed
  const auto start = SchedulerClock::now();
  scheduler.place(start, always);
  EXPECT_TRUE(scheduler.expire(start + 39s).empty());
  EXPECT_EQ(scheduler.expire(start + 41s).size(), 1u);
}

TEST(JobScheduler, AWorkerMissingDeadlinesInARowIsQuarantinedAndItsJobsRunElsewhere) {
  JobScheduler scheduler(options(10.0, 2), 7);
  scheduler.add_worker("alice", "a:1", 3, alice_sender);
  scheduler.enqueue(jobs_of(1, 3), 1e-3);
  const auto start = SchedulerClock::now();
  const auto placed = scheduler.place(start, always);
  ASSERT_EQ(placed.size(), 3u);
  // Slot 2 keeps progressing, slots 0 and 1 hang.
  scheduler.report_progress("alice", {{placed[2].slot, placed[2].assignment_id, 5}}, start + 9s);
  const auto expired = scheduler.expire(start + 11s);
  ASSERT_EQ(expired.size(), 2u);
  EXPECT_TRUE(expired[1].quarantined);
  EXPECT_EQ(scheduler.quarantined_workers(), 1u);
  EXPECT_EQ(scheduler.queued(), 3u) << "the progressing job goes elsewhere too";
  EXPECT_TRUE(scheduler.place(start + 11s, always).empty());
  scheduler.add_worker("bob", "b:1", 4, bob_sender);
  const auto moved = scheduler.place(start + 12s, always);
  ASSERT_EQ(moved.size(), 3u);
  for (const auto& placement : moved) EXPECT_EQ(placement.worker_id, "bob");
}

TEST(JobScheduler, AJobThatFailsOnEveryAttemptIsGivenUpPreferringOtherWorkers) {
  JobScheduler scheduler(options(10.0, 2, 3), 8);
  scheduler.add_worker("alice", "a:1", 1, alice_sender);
  scheduler.add_worker("bob", "b:1", 1, bob_sender);
  scheduler.enqueue(jobs_of(1, 1), 1e-3);
  const auto now = SchedulerClock::now();
  std::vector<std::string> tried;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    const auto placed = scheduler.place(now, always);
    ASSERT_EQ(placed.size(), 1u) << attempt;
    tried.push_back(placed[0].worker_id);
    ScheduledJob settled;
    ASSERT_EQ(scheduler.settle(
                  claim_for(placed[0], placed[0].worker_id == "alice" ? alice_sender : bob_sender),
                  settled),
              Verdict::accepted);
    const auto given_up = scheduler.job_failed(std::move(settled), placed[0].worker_id, "boom");
    EXPECT_EQ(given_up.has_value(), attempt == 3) << attempt;
    if (given_up) {
      EXPECT_EQ(given_up->attempts, 3);
    }
  }
  EXPECT_NE(tried[0], tried[1]) << "the retry goes to the worker it has not failed on";
  EXPECT_EQ(scheduler.queued(), 0u);
}

TEST(JobScheduler, ALostWorkersJobsGoBackToTheFrontOfTheQueue) {
  JobScheduler scheduler(options(), 9);
  scheduler.add_worker("alice", "a:1", 2, alice_sender);
  scheduler.enqueue(jobs_of(1, 4), 1e-3);
  const auto now = SchedulerClock::now();
  ASSERT_EQ(scheduler.place(now, always).size(), 2u);
  EXPECT_EQ(scheduler.remove_worker("alice"), 2u);
  scheduler.add_worker("bob", "b:1", 4, bob_sender);
  const auto placed = scheduler.place(now, always);
  ASSERT_EQ(placed.size(), 4u);
  EXPECT_LT(placed[0].job.point, 2);
  EXPECT_LT(placed[1].job.point, 2);
}

TEST(JobScheduler, ADroppedExperimentsRunningJobsHoldTheirSlotsUntilTheyAnswer) {
  JobScheduler scheduler(options(), 10);
  scheduler.add_worker("alice", "a:1", 1, alice_sender);
  scheduler.enqueue(jobs_of(1, 2), 1e-3);
  const auto now = SchedulerClock::now();
  const auto placed = scheduler.place(now, always);
  scheduler.drop_experiment(1);
  EXPECT_EQ(scheduler.queued(), 0u);
  EXPECT_EQ(scheduler.outstanding_jobs(1), 0);
  scheduler.enqueue(jobs_of(2, 1), 1e-3);
  EXPECT_TRUE(scheduler.place(now, always).empty());
  ScheduledJob settled;
  EXPECT_EQ(scheduler.settle(claim_for(placed[0], alice_sender), settled), Verdict::unknown);
  EXPECT_EQ(scheduler.place(now, always).size(), 1u);
}

TEST(JobScheduler, AWorkerThatCannotBeSentToGetsNothing) {
  JobScheduler scheduler(options(), 11);
  scheduler.add_worker("alice", "a:1", 2, alice_sender);
  scheduler.enqueue(jobs_of(1, 2), 1e-3);
  EXPECT_TRUE(
      scheduler.place(SchedulerClock::now(), [](const std::string&) { return false; }).empty());
  EXPECT_EQ(scheduler.queued(), 2u);
}

// Fair share (job_scheduler.hpp): a huge experiment queued first does not hold back a small
// one queued after it; the slots are shared between them, oldest first on a tie, and each
// experiment's jobs go in their own order.
TEST(JobScheduler, AHugeExperimentQueuedFirstSharesTheSlotsWithALaterOne) {
  JobScheduler scheduler(options(), 9);
  scheduler.add_worker("alice", "a:1", 4, alice_sender);
  scheduler.enqueue(jobs_of(1, 100), 1e-3);
  scheduler.enqueue(jobs_of(2, 3), 1e-3);
  const auto now = SchedulerClock::now();
  const auto placed = scheduler.place(now, always);
  ASSERT_EQ(placed.size(), 4u);
  std::vector<std::pair<std::int64_t, std::int64_t>> order;  // (experiment, point)
  for (const Placement& placement : placed)
    order.emplace_back(placement.job.experiment_id, placement.job.point);
  const std::vector<std::pair<std::int64_t, std::int64_t>> shared{{1, 0}, {2, 0}, {1, 1}, {2, 1}};
  EXPECT_EQ(order, shared);
  EXPECT_EQ(scheduler.queued_jobs(2), 1);

  // One job of each done: 1 running each, the tie to the oldest, then the other.
  ScheduledJob settled;
  ASSERT_EQ(scheduler.settle(claim_for(placed[0], alice_sender), settled), Verdict::accepted);
  ASSERT_EQ(scheduler.settle(claim_for(placed[1], alice_sender), settled), Verdict::accepted);
  auto next = scheduler.place(now, always);
  ASSERT_EQ(next.size(), 2u);
  EXPECT_EQ(std::make_pair(next[0].job.experiment_id, next[0].job.point), std::make_pair(1L, 2L));
  EXPECT_EQ(std::make_pair(next[1].job.experiment_id, next[1].job.point), std::make_pair(2L, 2L));
  // Experiment 2 has nothing queued any more: its freed slot goes to experiment 1.
  ASSERT_EQ(scheduler.settle(claim_for(next[1], alice_sender), settled), Verdict::accepted);
  next = scheduler.place(now, always);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(std::make_pair(next[0].job.experiment_id, next[0].job.point), std::make_pair(1L, 3L));
}

TEST(JobScheduler, AWorkersResultsAreCountedAsTheyArriveForWorkers) {
  JobScheduler scheduler(options(), 1);
  scheduler.add_worker("alice", "a:1", 1, alice_sender);
  scheduler.add_worker("bob", "b:1", 1, bob_sender);
  EXPECT_EQ(scheduler.workers(SchedulerClock::now())[0].trials, 0);
  scheduler.count_results("alice", 10, 0);
  scheduler.count_results("alice", 6, 0);
  scheduler.count_results("bob", 0, 1);
  scheduler.count_results("carol", 5, 0);  // gone meanwhile: nothing to count
  const auto views = scheduler.workers(SchedulerClock::now());
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].worker_id, "alice");
  EXPECT_EQ(views[0].trials, 16);
  EXPECT_EQ(views[0].analyses, 0);
  EXPECT_EQ(views[1].trials, 0);
  EXPECT_EQ(views[1].analyses, 1);
}

}  // namespace
}  // namespace bikeofc::coordinator
