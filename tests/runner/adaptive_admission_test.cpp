// Admission and planning of adaptive experiments (issue 28): a threshold spec whose planning
// would exhaust the coordinator (the review's 462-byte spec, OOM-killed at 2 GB) is refused
// at submission, exit 2, naming the limit; specs just under the limits (max_planning_bytes,
// max_planning_evaluations, by spec/planning_cost.hpp) are planned by a coordinator inside a
// real memory cgroup of 2 GiB with swap off, the units' MemoryMax=2G (memory_cgroup.hpp), and
// the same cgroup kills a coordinator whose limit was raised (so the limit is what keeps it
// alive); while thousands of thresholds plan (on the coordinator's planner thread) status
// answers within a second. The cgroup tests need root; they skip, saying why, without it.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/spec/planning_cost.hpp"
#include "memory_cgroup.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::seconds;

std::string threshold_spec(const std::string& name, nlohmann::json prior, int grid_points,
                           int levels, int round_size, int trial_budget = 64) {
  nlohmann::json spec{{"name", name},
                      {"kind", "threshold"},
                      {"model", "sdp"},
                      {"duration", 5},
                      {"dt", 0.01},
                      {"seed", 3},
                      {"threshold",
                       {{"stimulus", "noise"},
                        {"range", {0.002, 0.1}},
                        {"scale", "log"},
                        {"levels", levels},
                        {"target", 0.5},
                        {"trial_budget", trial_budget},
                        {"round_size", round_size},
                        {"prior", std::move(prior)}}}};
  if (grid_points > 1)
    spec["sweep"] = {{"speed_fraction", {{"linspace", {0.9, 1.1, grid_points}}}}};
  return spec.dump();
}

std::int64_t stored_thresholds(const std::string& database, std::int64_t id) {
  try {
    storage::ResultStore store(database, storage::OpenMode::read_only);
    return static_cast<std::int64_t>(store.thresholds(id).size());
  } catch (const std::exception&) {
    return 0;
  }
}

/// The shipped units' MemoryMax=2G (deploy/bikeofc-coordinator@.service).
constexpr std::int64_t unit_memory_max = std::int64_t{2} << 30;

/// The planning cost of a spec's only experiment, as admission estimates it.
spec::PlanningCost cost_of(const std::string& spec_text) {
  spec::SpecLimits unlimited;
  unlimited.max_planning_bytes = std::numeric_limits<std::int64_t>::max();
  unlimited.max_planning_evaluations = std::numeric_limits<std::int64_t>::max();
  const spec::ExperimentSpec experiment = spec::parse_spec_text(spec_text, unlimited).at(0);
  return spec::planning_cost(experiment.computation, experiment.point_count());
}

/// The review's OOM class: a 2000 x 200 x 20 prior on 41 levels, 8 GiB of model grid.
std::string oom_class_spec() {
  return threshold_spec(
      "oom", {{"threshold_points", 2000}, {"slope_points", 200}, {"lapse_points", 20}}, 1, 41, 32);
}

std::string megabytes(std::optional<std::int64_t> bytes) {
  return bytes ? std::to_string(*bytes >> 20) + " MiB" : std::string("(not reported)");
}

TEST(AdaptiveAdmission, APriorGridThatWouldExhaustTheCoordinatorIsRefusedAtSubmission) {
  RunnerHarness harness;
  MemoryCgroup cgroup(unit_memory_max);
  if (!cgroup.available()) GTEST_SKIP() << cgroup.unavailable_reason();
  const std::string database = harness.file("oom.db").string();
  auto& coordinator = start_coordinator_in(harness, cgroup, database, "coordinator.log");
  const std::string spec = oom_class_spec();
  EXPECT_LT(spec.size(), 500u) << "the review's class: a spec of a few hundred bytes";
  EXPECT_GT(cost_of(spec).bytes, unit_memory_max);
  const CommandResult submitted = harness.run_cli({"submit", harness.write_file("spec.json", spec),
                                                   "--domain", std::to_string(harness.domain())});
  EXPECT_EQ(submitted.exit_code, 2) << submitted.output;
  EXPECT_NE(submitted.output.find("max_planning_bytes = 1073741824"), std::string::npos)
      << submitted.output;
  EXPECT_FALSE(read_experiment(database, 1).has_value()) << "nothing stored";
  EXPECT_TRUE(coordinator.running());
  EXPECT_EQ(cgroup.oom_kills(), 0);
  std::cout << "cgroup peak " << megabytes(cgroup.peak_bytes()) << "\n";
  EXPECT_LT(cgroup.peak_bytes().value_or(0), std::int64_t{256} << 20);
}

// The limit is what keeps the coordinator alive: raised out of the way (as before issue 28
// had one), the same spec is accepted and planning it is killed by the 2 GiB cgroup.
TEST(AdaptiveAdmission, WithoutThePlanningLimitTheSameSpecIsKilledInsideTwoGigabytes) {
  RunnerHarness harness;
  MemoryCgroup cgroup(unit_memory_max);
  if (!cgroup.available()) GTEST_SKIP() << cgroup.unavailable_reason();
  const std::string database = harness.file("oom.db").string();
  auto& coordinator =
      start_coordinator_in(harness, cgroup, database, "coordinator.log",
                           {"--max-planning-bytes", std::to_string(1LL << 40),
                            "--max-planning-evaluations", std::to_string(1LL << 48)});
  const CommandResult submitted =
      harness.run_cli({"submit", harness.write_file("spec.json", oom_class_spec()), "--domain",
                       std::to_string(harness.domain()), "--testing-skip-local-check"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  ASSERT_TRUE(wait_until([&] { return !coordinator.running(); }, seconds(120)))
      << "a grid of 8 GiB planned inside 2 GiB?";
  std::cout << "killed: " << cgroup.oom_kills() << " OOM kill(s), cgroup peak "
            << megabytes(cgroup.peak_bytes()) << "\n";
  EXPECT_GE(cgroup.oom_kills(), 1);
}

/// The largest slope grid on a 2000 x S x 3 prior of 61 levels whose planning fits
/// max_planning_bytes: the spec just under the limit (S + 1 is refused).
TEST(AdaptiveAdmission, ASpecJustUnderThePlanningBytesLimitIsPlannedInsideTwoGigabytes) {
  const spec::SpecLimits limits;
  const auto spec_with = [](int slope_points) {
    return threshold_spec(
        "under", {{"threshold_points", 2000}, {"slope_points", slope_points}, {"lapse_points", 3}},
        1, 61, 1);
  };
  int slopes = 100;
  while (cost_of(spec_with(slopes + 1)).bytes <= limits.max_planning_bytes) ++slopes;
  const std::string spec = spec_with(slopes);
  const spec::PlanningCost cost = cost_of(spec);
  EXPECT_GT(cost.bytes, limits.max_planning_bytes * 99 / 100) << "just under the limit";
  EXPECT_THROW(spec::parse_spec_text(spec_with(slopes + 1), limits), std::invalid_argument);

  RunnerHarness harness;
  MemoryCgroup cgroup(unit_memory_max);
  if (!cgroup.available()) GTEST_SKIP() << cgroup.unavailable_reason();
  const std::string database = harness.file("under.db").string();
  auto& coordinator = start_coordinator_in(harness, cgroup, database, "coordinator.log");
  const CommandResult submitted = harness.run_cli({"submit", harness.write_file("spec.json", spec),
                                                   "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  // Round 0 planned (one trial per round keeps the placement short) and its threshold stored.
  ASSERT_TRUE(wait_until([&] { return stored_thresholds(database, 1) == 1; }, seconds(120)))
      << harness.read_log("coordinator.log");
  ASSERT_TRUE(coordinator.running()) << harness.read_log("coordinator.log");
  EXPECT_EQ(cgroup.oom_kills(), 0);
  const double rss = peak_rss_megabytes(coordinator.pid());
  std::cout << "2000 x " << slopes << " x 3 prior on 61 levels, estimated " << (cost.bytes >> 20)
            << " MiB (limit 1024 MiB): coordinator peak RSS " << rss << " MB, cgroup peak "
            << megabytes(cgroup.peak_bytes()) << " of 2048 MiB\n";
  EXPECT_LT(rss, static_cast<double>((cost.bytes >> 20) + 256)) << "the estimate bounds it";
}

/// Just under max_planning_evaluations: a round of R trials, each placed by a scan of every
/// level over a 2000 x 100 x 3 grid, with the largest R that admission accepts.
TEST(AdaptiveAdmission, ARoundJustUnderThePlanningEvaluationsLimitIsPlannedInsideTwoGigabytes) {
  const spec::SpecLimits limits;
  const auto spec_with = [](int round_size) {
    return threshold_spec("evaluations",
                          {{"threshold_points", 2000}, {"slope_points", 100}, {"lapse_points", 3}},
                          1, 41, round_size, std::max(round_size, 64));
  };
  int round = 1;
  while (cost_of(spec_with(2 * round)).evaluations <= limits.max_planning_evaluations) round *= 2;
  for (int step = round / 2; step > 0; step /= 2) {
    if (cost_of(spec_with(round + step)).evaluations <= limits.max_planning_evaluations)
      round += step;
  }
  const std::string spec = spec_with(round);
  const spec::PlanningCost cost = cost_of(spec);
  EXPECT_GT(cost.evaluations, limits.max_planning_evaluations * 99 / 100);
  EXPECT_THROW(spec::parse_spec_text(spec_with(round + 1), limits), std::invalid_argument);

  RunnerHarness harness;
  MemoryCgroup cgroup(unit_memory_max);
  if (!cgroup.available()) GTEST_SKIP() << cgroup.unavailable_reason();
  const std::string database = harness.file("evaluations.db").string();
  auto& coordinator = start_coordinator_in(harness, cgroup, database, "coordinator.log");
  const CommandResult submitted = harness.run_cli({"submit", harness.write_file("spec.json", spec),
                                                   "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  const auto submitted_at = Clock::now();
  ASSERT_TRUE(wait_until([&] { return stored_thresholds(database, 1) == 1; }, seconds(300)))
      << harness.read_log("coordinator.log");
  const double planning_seconds =
      std::chrono::duration<double>(Clock::now() - submitted_at).count();
  ASSERT_TRUE(coordinator.running()) << harness.read_log("coordinator.log");
  EXPECT_EQ(cgroup.oom_kills(), 0);
  std::cout << "a round of " << round
            << " trials on 41 levels x 600,000 grid points: " << cost.evaluations
            << " evaluations (limit " << limits.max_planning_evaluations << "), planned in "
            << planning_seconds << " s; cgroup peak " << megabytes(cgroup.peak_bytes()) << "\n";
}

TEST(AdaptiveAdmission, StatusAnswersWithinASecondWhileThreeThousandThresholdsPlan) {
  RunnerHarness harness;
  const std::string database = harness.file("plan.db").string();
  harness.start_coordinator(database, "coordinator.log");
  setenv("CYCLONEDDS_URI", (std::string("file://") + BIKEOFC_TEST_DDS_CONFIG).c_str(), 1);
  protocol::DeploymentChoice choice;
  choice.domain = harness.domain();
  protocol::CoordinatorClient client(protocol::resolve_deployment(choice));
  ASSERT_TRUE(client.wait_for_coordinator(seconds(30)));
  // 3,000 thresholds of a 51 x 8 x 2 prior on 41 levels: round 0's placement is about 3e9
  // grid evaluations, seconds of the planner's thread.
  const std::string spec = threshold_spec(
      "plan", {{"threshold_points", 51}, {"slope_points", 8}, {"lapse_points", 2}}, 3000, 41, 32);
  const CommandResult submitted =
      harness.run_cli({"submit", harness.write_file("spec.json", spec), "--domain",
                       std::to_string(harness.domain()), "--timeout", "120"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  double slowest = 0;
  int answers_while_planning = 0;
  const auto deadline = Clock::now() + seconds(300);
  while (Clock::now() < deadline && stored_thresholds(database, 1) == 0) {
    // Asked while round 0 is being planned (its thresholds are stored when it is done).
    const auto asked = Clock::now();
    const protocol::Reply reply = client.call(protocol::RequestKind::status, 0, "", seconds(60));
    const double waited = std::chrono::duration<double>(Clock::now() - asked).count();
    ASSERT_EQ(reply.status, protocol::ReplyStatus::ok);
    slowest = std::max(slowest, waited);
    ++answers_while_planning;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::cout << answers_while_planning << " status answers while planning, slowest " << slowest
            << " s\n";
  EXPECT_GE(answers_while_planning, 3) << "the planning was too quick to show anything";
  EXPECT_LT(slowest, 1.0);
  EXPECT_EQ(stored_thresholds(database, 1), 3000) << harness.read_log("coordinator.log");
}

}  // namespace
}  // namespace bikeofc::testing
