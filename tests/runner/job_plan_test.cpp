// How experiments are cut into jobs, including a resumed experiment's missing trials.

#include "bikeofc/coordinator/job_plan.hpp"

#include <gtest/gtest.h>

#include "bikeofc/core/check.hpp"

namespace bikeofc::coordinator {
namespace {

spec::ExperimentSpec experiment(int trials, int points, int job_size, double duration = 10) {
  nlohmann::json document{{"name", "plan"},
                          {"model", "sdp"},
                          {"trials", trials},
                          {"duration", duration},
                          {"dt", 0.01},
                          {"seed", 1},
                          {"parameters", {{"noise", 0.015}}},
                          {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, points}}}}}}};
  if (job_size > 0) document["job_size"] = job_size;
  return spec::parse_experiment(document);
}

const protocol::TrialRange& range(const Job& job) {
  return std::get<protocol::TrialRange>(job.work);
}

std::int64_t covered(const std::vector<Job>& jobs) {
  std::int64_t trials = 0;
  for (const Job& job : jobs) trials += range(job).count;
  return trials;
}

TEST(JobPlan, SpecJobSizeIsEvenedOutWithinAPoint) {
  const auto spec = experiment(100, 3, 30);
  EXPECT_EQ(job_size_for(spec), 25);  // ceil(100 / ceil(100 / 30))
  const auto jobs = plan_jobs(spec, 7);
  ASSERT_EQ(jobs.size(), 12u);
  EXPECT_EQ(covered(jobs), 300);
  for (const Job& job : jobs) {
    EXPECT_EQ(job.experiment_id, 7);
    EXPECT_EQ(range(job).count, 25);
    EXPECT_EQ(range(job).first_trial % 25, 0);
  }
}

TEST(JobPlan, SummaryJobsAreWholeBlocksAlignedToMultiplesOf64) {
  auto document = nlohmann::json{
      {"name", "plan"}, {"model", "sdp"},
      {"trials", 300},  {"store", "summary"},
      {"job_size", 30}, {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, 2}}}}}}};
  const auto spec = spec::parse_experiment(document);
  EXPECT_EQ(job_size_for(spec), 64);  // 30 evened out to 30, then a whole block
  const auto jobs = plan_jobs(spec, 1);
  EXPECT_EQ(covered(jobs), 600);
  for (const Job& job : jobs) {
    EXPECT_TRUE(range(job).summarize);
    EXPECT_EQ(range(job).first_trial % 64, 0);
    EXPECT_TRUE(range(job).count == 64 || range(job).first_trial + range(job).count == 300);
  }
  // Resumed with the blocks of trials 0..127 of point 1 stored: only whole blocks are missing.
  std::vector<std::pair<std::int64_t, std::int64_t>> stored;
  for (int t = 0; t < 128; ++t) stored.emplace_back(1, t);
  const auto rest = plan_jobs(spec, 1, stored);
  EXPECT_EQ(covered(rest), 600 - 128);
  for (const Job& job : rest) EXPECT_EQ(range(job).first_trial % 64, 0);
  // Fewer trials than a block: one job of them all.
  document["trials"] = 24;
  EXPECT_EQ(job_size_for(spec::parse_experiment(document)), 24);
  // A rows experiment's ranges never ask for summaries.
  for (const Job& job : plan_jobs(experiment(100, 2, 30), 1)) EXPECT_FALSE(range(job).summarize);
}

TEST(JobPlan, DefaultSizeTargetsAFractionOfASecondAndSpreadsSmallSweeps) {
  const auto big = experiment(1000, 13, 0, 60);  // 3 ms per trial: ~100 trials per job
  EXPECT_GE(job_size_for(big), 50);
  EXPECT_LE(job_size_for(big), 200);
  const auto small = experiment(8, 3, 0);  // 24 trials: one trial per job
  EXPECT_EQ(job_size_for(small), 1);
}

TEST(JobPlan, ResumePlansExactlyTheMissingTrials) {
  const auto spec = experiment(10, 2, 5);
  // Point 0 fully stored, point 1 has trials 0, 1 and 7 stored.
  std::vector<std::pair<std::int64_t, std::int64_t>> stored;
  for (int t = 0; t < 10; ++t) stored.emplace_back(0, t);
  stored.emplace_back(1, 0);
  stored.emplace_back(1, 1);
  stored.emplace_back(1, 7);
  const auto jobs = plan_jobs(spec, 1, stored);
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs[0].point, 1);
  EXPECT_EQ(range(jobs[0]).first_trial, 2);
  EXPECT_EQ(range(jobs[0]).count, 3);  // 2, 3, 4
  EXPECT_EQ(range(jobs[1]).first_trial, 5);
  EXPECT_EQ(range(jobs[1]).count, 2);  // 5, 6
  EXPECT_EQ(range(jobs[2]).first_trial, 8);
  EXPECT_EQ(range(jobs[2]).count, 2);  // 8, 9
  EXPECT_TRUE(plan_jobs(spec, 1,
                        [] {
                          std::vector<std::pair<std::int64_t, std::int64_t>> all;
                          for (int p = 0; p < 2; ++p)
                            for (int t = 0; t < 10; ++t) all.emplace_back(p, t);
                          return all;
                        }())
                  .empty());
}

spec::ExperimentSpec stability_map(int points) {
  return spec::parse_experiment(
      {{"name", "map"},
       {"model", "sdp"},
       {"kind", "stability"},
       {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, points}}}}}}});
}

// A stability experiment's jobs are its points' analyses: no trial range, one per point.
TEST(JobPlan, AStabilityExperimentHasOneAnalysisJobPerPoint) {
  const auto spec = stability_map(5);
  EXPECT_EQ(job_size_for(spec), 1);
  const auto jobs = plan_jobs(spec, 3);
  ASSERT_EQ(jobs.size(), 5u);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(jobs[i].experiment_id, 3);
    EXPECT_EQ(jobs[i].point, static_cast<std::int64_t>(i));
    EXPECT_TRUE(std::holds_alternative<protocol::PointAnalysis>(jobs[i].work));
    EXPECT_EQ(protocol::result_count(jobs[i].work), 1);
  }
}

TEST(JobPlan, ResumePlansTheAnalysesOfThePointsNotAnalysed) {
  const auto spec = stability_map(6);
  const auto jobs = plan_jobs(spec, 1, {}, {0, 2, 3});
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs[0].point, 1);
  EXPECT_EQ(jobs[1].point, 4);
  EXPECT_EQ(jobs[2].point, 5);
  // Stored trial keys do not count for a stability experiment.
  EXPECT_EQ(plan_jobs(spec, 1, {{0, 0}, {1, 0}}).size(), 6u);
  EXPECT_TRUE(plan_jobs(spec, 1, {}, {0, 1, 2, 3, 4, 5}).empty());
}

// Its trials are placed round by round; cutting it into per-point jobs would run it as a grid.
TEST(JobPlan, AThresholdExperimentHasNoPerPointJobs) {
  const auto spec = spec::parse_experiment(
      {{"name", "threshold"},
       {"kind", "threshold"},
       {"model", "sdp"},
       {"threshold",
        {{"stimulus", "noise"}, {"range", {0.002, 0.1}}, {"target", 0.05}, {"trial_budget", 50}}}});
  EXPECT_THROW(JobCursor(1, spec, {}), core::InternalError);
}

}  // namespace
}  // namespace bikeofc::coordinator
