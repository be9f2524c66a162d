// Issue 13 item 3: the instruction set a worker runs its trials in is its own choice (the
// widest its CPU has, or BIKEOFC_TRIAL_ISA), is recorded with each result, and changes no
// result. Real coordinator and workers, each worker on another instruction set, one
// experiment; every stored trial against a run of the portable path alone.

#include <gtest/gtest.h>

#include <map>
#include <regex>

#include "bikeofc/core/batched_trials.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

std::string isa_variable(const std::string& name) {
  return std::string(core::trial_isa_variable) + "=" + name;
}

// The instruction set a stored row's build flags name.
std::string recorded_isa(const std::string& build_flags) {
  static const std::regex pattern(", trials in ([a-z0-9]+) lanes$");
  std::smatch match;
  return std::regex_search(build_flags, match, pattern) ? match[1].str() : "";
}

TEST(LaneIsaRunner, WorkersOnEveryInstructionSetStoreTheSameTrials) {
  std::vector<std::string> isas;
  for (const int width : core::batched_lane_widths()) isas.push_back(core::lane_isa_name(width));
  if (isas.size() < 2) GTEST_SKIP() << "this build runs its trials in one way only";

  RunnerHarness harness;
  // 5 s SDP trials of the default Dormand-Prince, several skidding: per-lane step sizes and
  // lanes refilled mid-batch.
  const std::string spec = harness.write_file("spec.json", sweep_spec("isas", 24, 4, 6, 3, 0.03));
  const std::string database = harness.file("mixed.db").string();
  harness.start_coordinator(database, "coordinator.log");
  for (const std::string& isa : isas)
    harness.start_worker(1, "worker-" + isa + ".log", {isa_variable(isa)});
  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "done"); }, seconds(120)));
  const auto mixed = trial_rows(database, 1);

  // The reference: the same spec with the workers on the portable path alone.
  const std::string reference_db = harness.file("portable.db").string();
  const CommandResult run =
      harness.run_cli({"run", spec, "--db", reference_db, "--workers", "1", "--domain",
                       std::to_string(harness.other_domain()), "--quiet"},
                      {isa_variable("doubles")});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto portable = trial_rows(reference_db, 1);

  ASSERT_EQ(mixed.size(), 96u);
  ASSERT_EQ(portable.size(), mixed.size());
  std::map<std::string, int> rows_per_isa;
  int skids = 0;
  for (std::size_t i = 0; i < mixed.size(); ++i) {
    const std::string isa = recorded_isa(mixed[i].build_flags);
    ASSERT_NE(std::find(isas.begin(), isas.end(), isa), isas.end()) << mixed[i].build_flags;
    ++rows_per_isa[isa];
    EXPECT_EQ(recorded_isa(portable[i].build_flags), "doubles");
    // Every result column, doubles compared with == (bit for bit but for NaN).
    EXPECT_EQ(mixed[i].point, portable[i].point);
    EXPECT_EQ(mixed[i].trial, portable[i].trial);
    EXPECT_TRUE(mixed[i].result == portable[i].result)
        << "point " << mixed[i].point << " trial " << mixed[i].trial << " in " << isa;
    skids += mixed[i].result.skid;
  }
  EXPECT_GT(skids, 0) << "no trial skidded: the refill of lanes went untested";
  EXPECT_LT(skids, static_cast<int>(mixed.size()));
  // At least two instruction sets stored trials of this one experiment.
  EXPECT_GE(rows_per_isa.size(), 2u);
  for (const auto& [isa, count] : rows_per_isa) std::cout << isa << ": " << count << " trials\n";
}

TEST(LaneIsaRunner, AWorkerAskedForAnInstructionSetItCannotRunSaysSoAndStops) {
  RunnerHarness harness;
  protocol::ChildProcess& worker = harness.start_worker(1, "worker.log", {isa_variable("avx1024")});
  ASSERT_TRUE(worker.wait_for(seconds(20)).has_value());
  const std::string log = harness.read_log("worker.log");
  EXPECT_NE(log.find("BIKEOFC_TRIAL_ISA=avx1024"), std::string::npos) << log;
  EXPECT_NE(log.find("doubles, sse2"), std::string::npos) << log;
}

}  // namespace
}  // namespace bikeofc::testing
