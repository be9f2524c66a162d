// ThresholdRounds (kinds/threshold/coordinator/threshold_rounds.hpp) without processes: a round is
// published only when the previous one is stored, depends on the stored outcomes alone, and a fresh
// planner (a restarted coordinator) rebuilt from the stored trials continues identically.

#include "threshold/coordinator/threshold_rounds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace bikeofc::coordinator {
namespace {

using storage::TrialOutcomeKey;

spec::ExperimentSpec threshold_spec(nlohmann::json threshold, nlohmann::json sweep = nullptr) {
  nlohmann::json document{{"name", "rounds"},
                          {"kind", "threshold"},
                          {"model", "sdp"},
                          {"seed", 3},
                          {"threshold", std::move(threshold)}};
  if (!sweep.is_null()) document["sweep"] = std::move(sweep);
  return spec::parse_experiment(document);
}

spec::ExperimentSpec noise_spec() {
  return threshold_spec({{"stimulus", "noise"},
                         {"range", {0.002, 0.1}},
                         {"scale", "log"},
                         {"levels", 21},
                         {"target", 0.5},
                         {"trial_budget", 60},
                         {"round_size", 8}},
                        {{"speed_fraction", {0.95, 1.05}}});
}

// A synthetic simulator: trial (point, trial) skids when a hash of its key falls below a
// logistic of the stimulus level (the point's place on the stimulus axis).
bool synthetic_skid(std::int64_t point, std::int64_t trial, std::int64_t levels) {
  const double u = static_cast<double>(point % levels) / static_cast<double>(levels - 1);
  std::seed_seq seed{static_cast<int>(point), static_cast<int>(trial)};
  std::mt19937_64 random(seed);
  const double draw = std::uniform_real_distribution<double>(0.0, 1.0)(random);
  return draw < 1.0 / (1.0 + std::exp(-25.0 * (u - 0.6)));
}

std::vector<TrialOutcomeKey> run(const std::vector<Job>& jobs, std::int64_t levels) {
  std::vector<TrialOutcomeKey> outcomes;
  for (const Job& job : jobs) {
    const auto& range = std::get<protocol::TrialRange>(job.work);
    for (std::int64_t trial = range.first_trial; trial < range.first_trial + range.count; ++trial)
      outcomes.push_back({job.point, trial, synthetic_skid(job.point, trial, levels)});
  }
  return outcomes;
}

void merge(std::vector<TrialOutcomeKey>& stored, std::vector<TrialOutcomeKey> more) {
  stored.insert(stored.end(), more.begin(), more.end());
  std::sort(stored.begin(), stored.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a.point, a.trial) < std::make_pair(b.point, b.trial);
  });
}

std::int64_t trial_count(const std::vector<Job>& jobs) {
  std::int64_t count = 0;
  for (const Job& job : jobs) count += std::get<protocol::TrialRange>(job.work).count;
  return count;
}

TEST(ThresholdRounds, RoundZeroIsARoundOfEachThresholdNumberedFromZero) {
  const auto spec = noise_spec();
  ThresholdRounds rounds(7, spec);
  const std::vector<Job> jobs = rounds.advance({});
  EXPECT_EQ(trial_count(jobs), 2 * 8);
  std::set<std::pair<std::int64_t, std::int64_t>> keys;
  for (const Job& job : jobs) {
    EXPECT_EQ(job.experiment_id, 7);
    const auto& range = std::get<protocol::TrialRange>(job.work);
    for (std::int64_t trial = range.first_trial; trial < range.first_trial + range.count; ++trial) {
      EXPECT_LT(trial, 8);
      // The first grid point's levels are points 0..20, the second's 21..41.
      EXPECT_TRUE(keys.insert({job.point / 21, trial}).second) << "a trial number used twice";
    }
  }
  EXPECT_EQ(keys.size(), 16u);
  EXPECT_FALSE(rounds.done());
  // Nothing stored: the same round again, never a new one.
  EXPECT_EQ(trial_count(rounds.advance({})), 16);
  for (const auto& row : rounds.rows()) {
    EXPECT_EQ(row.status, "running");
    EXPECT_EQ(row.trials, 0);
    EXPECT_EQ(row.rounds, 0);
    EXPECT_FALSE(row.values.contains("noise"));
    EXPECT_TRUE(row.values.contains("speed_fraction"));
  }
}

TEST(ThresholdRounds, AnIncompleteRoundRepublishesOnlyItsMissingTrials) {
  const auto spec = noise_spec();
  ThresholdRounds rounds(1, spec);
  const std::vector<Job> jobs = rounds.advance({});
  auto outcomes = run(jobs, 21);
  std::vector<TrialOutcomeKey> stored;
  merge(stored, {outcomes.begin(), outcomes.begin() + 5});
  const std::vector<Job> missing = rounds.advance(stored);
  EXPECT_EQ(trial_count(missing), 16 - 5);
  for (const Job& job : missing) {
    const auto& range = std::get<protocol::TrialRange>(job.work);
    for (const auto& key : stored) {
      EXPECT_FALSE(key.point == job.point && key.trial >= range.first_trial &&
                   key.trial < range.first_trial + range.count)
          << "a stored trial published again";
    }
  }
  for (const auto& row : rounds.rows()) EXPECT_EQ(row.rounds, 0);
}

// The whole run: round after round against the synthetic simulator; at every round a fresh
// planner rebuilt from the stored trials publishes exactly what the running one publishes.
TEST(ThresholdRounds, ARestartedPlannerContinuesIdenticallyToTheEnd) {
  const auto spec = noise_spec();
  ThresholdRounds rounds(1, spec);
  std::vector<TrialOutcomeKey> stored;
  std::vector<Job> jobs = rounds.advance(stored);
  int published = 0;
  while (!jobs.empty()) {
    ++published;
    merge(stored, run(jobs, 21));
    jobs = rounds.advance(stored);
    ThresholdRounds restarted(1, spec);
    const std::vector<Job> again = restarted.advance(stored);
    ASSERT_EQ(again.size(), jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      EXPECT_EQ(again[i].point, jobs[i].point);
      EXPECT_EQ(again[i].work, jobs[i].work);
    }
    EXPECT_EQ(restarted.rows(), rounds.rows());
    ASSERT_LT(published, 100);
  }
  EXPECT_TRUE(rounds.done());
  for (const auto& row : rounds.rows()) {
    EXPECT_EQ(row.status, "budget_spent");
    EXPECT_EQ(row.trials, 60);
    EXPECT_EQ(row.rounds, 8);  // 7 rounds of 8, then the budget's last 4
    EXPECT_LE(row.interval_low, row.estimate);
    EXPECT_LE(row.estimate, row.interval_high);
    // The synthetic edge is at u = 0.6 of the log range.
    const double truth = 0.002 * std::pow(0.1 / 0.002, 0.6);
    EXPECT_LT(row.interval_low, truth * 1.5);
    EXPECT_GT(row.interval_high, truth / 1.5);
  }
  EXPECT_EQ(static_cast<std::int64_t>(stored.size()), 2 * 60);
}

// Fed only the trials stored since its last call (the coordinator's incremental reading,
// ResultStore::trial_outcomes_after), in pieces that split rounds, a planner publishes what
// one fed every stored trial publishes, round for round, to the same end.
TEST(ThresholdRounds, FedOnlyTheNewTrialsItPlansAsFedThemAll) {
  const auto spec = noise_spec();
  ThresholdRounds all(1, spec), incremental(1, spec);
  std::vector<TrialOutcomeKey> stored;
  std::vector<Job> jobs = all.advance(stored);
  ASSERT_EQ(incremental.advance({}).size(), jobs.size());
  int published = 0;
  while (!jobs.empty()) {
    ASSERT_LT(++published, 100);
    auto outcomes = run(jobs, 21);
    // The round stored in two pieces, every other trial first: each threshold's round is
    // left incomplete by the first.
    std::vector<TrialOutcomeKey> first, second;
    for (std::size_t i = 0; i < outcomes.size(); ++i)
      (i % 2 == 0 ? first : second).push_back(outcomes[i]);
    merge(first, {});
    merge(second, {});
    const std::vector<Job> rest = incremental.advance(first);
    EXPECT_EQ(trial_count(rest), static_cast<std::int64_t>(second.size()));
    const std::vector<Job> next = incremental.advance(second);
    merge(stored, outcomes);
    jobs = all.advance(stored);
    ASSERT_EQ(next.size(), jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      EXPECT_EQ(next[i].point, jobs[i].point);
      EXPECT_EQ(next[i].work, jobs[i].work);
    }
    EXPECT_EQ(incremental.rows(), all.rows());
  }
  EXPECT_TRUE(incremental.done());
}

TEST(ThresholdRounds, AWindowsEdgesUseTheirOwnSidesAndTrialNumbers) {
  const auto spec = threshold_spec({{"stimulus", "speed_fraction"},
                                    {"range", {0.9, 1.1}},
                                    {"levels", 21},
                                    {"target", 0.5},
                                    {"window", {{"inside", 1.0}}},
                                    {"interval_width", 0.001},
                                    {"trial_budget", 40},
                                    {"round_size", 10}});
  ThresholdRounds rounds(1, spec);
  const std::vector<Job> jobs = rounds.advance({});
  EXPECT_EQ(trial_count(jobs), 20);
  for (const Job& job : jobs) {
    const auto& range = std::get<protocol::TrialRange>(job.work);
    if (range.first_trial < 40) {
      EXPECT_LE(job.point, 10) << "the lower edge's levels are at or below inside (level 10)";
      EXPECT_LE(range.first_trial + range.count, 10);
    } else {
      EXPECT_GE(job.point, 10);
      EXPECT_LE(range.first_trial + range.count, 50);
    }
  }
  const auto rows = rounds.rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].edge, "lower");
  EXPECT_EQ(rows[1].edge, "upper");
  EXPECT_LE(rows[0].interval_high, 1.0);
  EXPECT_GE(rows[1].interval_low, 1.0);
}

TEST(ThresholdRounds, AThresholdStopsWhenItsIntervalIsNarrowEnough) {
  // A width (nearly the whole range) that any posterior meets: converged after round 0, not one
  // trial more.
  const auto spec = threshold_spec({{"stimulus", "noise"},
                                    {"range", {0.002, 0.1}},
                                    {"target", 0.5},
                                    {"interval_width", 0.0975},
                                    {"trial_budget", 100},
                                    {"round_size", 4}});
  ThresholdRounds rounds(1, spec);
  const auto stored = run(rounds.advance({}), 41);
  EXPECT_TRUE(rounds.advance(stored).empty());
  EXPECT_TRUE(rounds.done());
  EXPECT_EQ(rounds.rows().at(0).status, "converged");
  EXPECT_EQ(rounds.rows().at(0).trials, 4);
}

}  // namespace
}  // namespace bikeofc::coordinator
