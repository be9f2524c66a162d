// Boundary experiments on the real coordinator, workers and `bikeofc` (issue 15 item 3): the
// boundary traced level by level by the workers is the one analysis::trace_boundary traces in
// one process, bit for bit, with 1 and 3 workers, and after the coordinator is killed mid-run
// and restarted (docs/ADAPTIVE.md). Each test on its own DDS domain and in its own temporary
// directory (runner_harness.hpp).

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>

#include "bikeofc/analysis/boundary_tracing.hpp"
#include "bikeofc/core/stability_rate.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

// [W]'s rider A on the SDP in the (kb1, kb2) plane at two steering delays: two boundaries,
// each of a 9-point coarse grid refined twice (33 x 33 lattice).
nlohmann::json boundary_document() {
  return {{"name", "rider-a-boundary"},
          {"kind", "boundary"},
          {"model", "sdp"},
          {"dt", 0.005},
          {"parameters", {{"controller", "pd_delay"}, {"subject", "A"}, {"speed", 2.0}}},
          {"sweep", {{"tau3", {0.2, 0.3}}}},
          {"boundary",
           {{"x", {{"parameter", "kb1"}, {"range", {0, 30}}}},
            {"y", {{"parameter", "kb2"}, {"range", {0, 10}}}},
            {"coarse_points", 9},
            {"levels", 2}}}};
}

std::vector<storage::StoredBoundary> boundaries(const std::string& database) {
  storage::ResultStore store(database, storage::OpenMode::read_only);
  return store.boundaries(1);
}

std::vector<std::int64_t> analysed(const std::string& database) {
  storage::ResultStore store(database, storage::OpenMode::read_only);
  std::vector<std::int64_t> points;
  for (const auto& [point, stability] : store.stored_analyses(1)) points.push_back(point);
  return points;
}

// The same boundaries traced here, each point's analysis computed in this process from the
// spec's own sweep point.
std::vector<analysis::TracedBoundary> traced_in_process() {
  const spec::ExperimentSpec experiment = spec::parse_experiment(boundary_document());
  const auto& boundary = std::get<spec::BoundaryComputation>(experiment.computation);
  const std::int64_t n = analysis::boundary_lattice_points(boundary.settings);
  std::vector<analysis::TracedBoundary> traced;
  for (std::int64_t grid_point = 0; grid_point < experiment.point_count() / (n * n); ++grid_point) {
    const auto rate = [&](double x, double y) {
      // The sweep point of the lattice point at (x, y): found by its coordinates.
      for (std::int64_t i = 0; i < n; ++i) {
        if (analysis::lattice_coordinate(boundary.x_range, static_cast<int>(i),
                                         static_cast<int>(n)) != x)
          continue;
        for (std::int64_t j = 0; j < n; ++j) {
          if (analysis::lattice_coordinate(boundary.y_range, static_cast<int>(j),
                                           static_cast<int>(n)) != y)
            continue;
          const spec::SweepPoint point = experiment.point(grid_point * n * n + i * n + j);
          EXPECT_EQ(point.values.at("kb1").get<double>(), x);
          EXPECT_EQ(point.values.at("kb2").get<double>(), y);
          return core::stability_rate(core::point_stability(point.point));
        }
      }
      ADD_FAILURE() << "(" << x << ", " << y << ") is no lattice point";
      return 0.0;
    };
    traced.push_back(
        analysis::trace_boundary(rate, boundary.x_range, boundary.y_range, boundary.settings));
  }
  return traced;
}

void expect_as_traced_in_process(const std::vector<storage::StoredBoundary>& rows) {
  const auto expected = traced_in_process();
  ASSERT_EQ(rows.size(), expected.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].status, "done");
    EXPECT_EQ(rows[k].level, 3);
    EXPECT_EQ(rows[k].lattice_points, 33);
    EXPECT_EQ(rows[k].evaluations, static_cast<std::int64_t>(expected[k].samples.size()));
    EXPECT_FALSE(rows[k].polylines.empty()) << "rider A's SDP map has a stable band";
    EXPECT_EQ(rows[k].polylines, expected[k].polylines) << "boundary " << k;
    EXPECT_LT(rows[k].evaluations, 33 * 33);
  }
  EXPECT_NE(rows[0].polylines, rows[1].polylines) << "the two delays differ";
}

TEST(BoundaryRunner, OneAndThreeWorkersTraceWhatOneProcessTraces) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", boundary_document().dump(2));
  reference_rows(harness, spec, "one.db", 1);
  reference_rows(harness, spec, "three.db", 3);
  const auto one = boundaries(harness.file("one.db").string());
  expect_as_traced_in_process(one);
  EXPECT_EQ(one, boundaries(harness.file("three.db").string()));
  EXPECT_EQ(analysed(harness.file("one.db").string()), analysed(harness.file("three.db").string()));
}

TEST(BoundaryRunner, KilledAndRestartedCoordinatorContinuesIdentically) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", boundary_document().dump(2));
  const std::string database = harness.file("boundary.db").string();
  protocol::ChildProcess& first = harness.start_coordinator(database, "coordinator-1.log");
  const std::vector<std::string> slow{"BIKEOFC_TESTING_TRIAL_SLEEP_US=20000"};
  harness.start_worker(1, "worker-1.log", slow);
  harness.start_worker(1, "worker-2.log", slow);
  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  // Past the coarse grids (2 x 81 points), into the refinements.
  ASSERT_TRUE(wait_until([&] { return analysed(database).size() >= 200; }, seconds(60)));
  first.send_signal(SIGKILL);
  first.wait_for(seconds(5));
  const auto before = analysed(database);
  ASSERT_EQ(boundaries(database).size(), 2u);
  ASSERT_NE(boundaries(database).front().status, "done") << "the kill landed after the run";

  harness.start_coordinator(database, "coordinator-2.log");
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "done"); }, seconds(120)));
  const auto after = analysed(database);
  for (const std::int64_t point : before)
    EXPECT_TRUE(std::binary_search(after.begin(), after.end(), point)) << point;
  reference_rows(harness, spec, "reference.db", 2);
  EXPECT_EQ(after, analysed(harness.file("reference.db").string()))
      << "no point analysed that the trace does not ask for";
  const auto rows = boundaries(database);
  expect_as_traced_in_process(rows);
  EXPECT_EQ(rows, boundaries(harness.file("reference.db").string()));
}

}  // namespace
}  // namespace bikeofc::testing
