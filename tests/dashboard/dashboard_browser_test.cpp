// The dashboard's page in headless Chromium (Debian's package) while `bikeofc run` runs a
// sweep: the page loads, the running experiment's progress grows between two loads, and once
// the sweep is done the figure's markers carry the numbers `bikeofc results --format json`
// prints. The run has its own DDS domain and directory (RunnerHarness); every child process
// is killed when the test ends, however it ends. Skips, saying why, without chromium.

#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "dashboard_process.hpp"
#include "runner_harness.hpp"
#include "stored_experiment.hpp"

namespace {

using bikeofc::testing::RunnerHarness;
using nlohmann::json;

// The speed window of the SDP at two noise levels: 8 points of 4000 trials of 30 s, most
// without skid, a sweep of ~18 s on one worker (trials are fast: SIMD lanes), long enough
// for two page loads while it runs.
constexpr const char* kSpec = R"({"name": "dashboard-e2e", "model": "sdp", "trials": 4000,
  "duration": 30, "dt": 0.01, "seed": 3, "combine": "grid",
  "sweep": [{"speed_fraction": [0.9, 0.95, 1.0, 1.05]}, {"noise": [0.005, 0.015]}]})";
constexpr std::int64_t kPoints = 8, kTrials = 8 * 4000;

/// The page's DOM after Chromium ran its script for 3 s of virtual time (a first poll and
/// its figure; the log holds Chromium's stderr too).
std::string dump_dom(RunnerHarness& harness, const std::string& url, const std::string& name) {
  auto& browser =
      harness.start_child({BIKEOFC_TEST_CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                           "--user-data-dir=" + harness.file("chromium-profile").string(),
                           "--virtual-time-budget=3000", "--dump-dom", url},
                          name);
  const auto code = browser.wait_for(std::chrono::seconds(30));
  EXPECT_EQ(code, 0) << harness.read_log(name);
  return harness.read_log(name);
}

/// data-done of experiment 1's row; -1 when the page shows no such row.
std::int64_t progress_shown(const std::string& dom) {
  std::smatch match;
  const std::regex row(R"re(<tr class="experiment[^"]*" data-id="1" data-done="(\d+)")re");
  if (!std::regex_search(dom, match, row)) return -1;
  return std::stoll(match[1]);
}

struct Marker {
  double skid_pct, low, high;
};

/// The skid panel's markers by point.
std::map<std::int64_t, Marker> skid_markers(const std::string& dom) {
  std::map<std::int64_t, Marker> markers;
  const std::regex marker(
      R"re(class="marker" data-point="(\d+)" data-trials="\d+" data-skid-pct="([^"]+)" )re"
      R"re(data-skid-ci-low="([^"]+)" data-skid-ci-high="([^"]+)")re");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), marker); it != std::sregex_iterator();
       ++it) {
    markers[std::stoll((*it)[1])] = {std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])};
  }
  return markers;
}

bool have_chromium() {
  const std::string chromium = BIKEOFC_TEST_CHROMIUM;
  return !chromium.empty() && access(chromium.c_str(), X_OK) == 0;
}
constexpr const char* kNoChromium =
    "chromium is not installed (scripts/setup installs it): the dashboard's browser test "
    "cannot run";

TEST(DashboardBrowser, ShowsARunningSweepAndItsFigureMatchesResults) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromium;
  RunnerHarness harness;
  const std::string database = harness.file("run.db").string();
  auto& run =
      harness.start_cli({"run", harness.write_file("spec.json", kSpec), "--db", database,
                         "--domain", std::to_string(harness.domain()), "--workers", "1", "--quiet"},
                        "run.log");
  ASSERT_TRUE(bikeofc::testing::wait_until(
      [&] { return bikeofc::testing::stored_trials(database, 1) > 0; }, std::chrono::seconds(30)))
      << harness.read_log("run.log");
  DashboardProcess dashboard({"--db", database}, harness.file("dashboard.log").string());
  const std::string url = dashboard.url + "#experiment=1";

  const std::string first = dump_dom(harness, url, "dom-1.html");
  const std::int64_t first_done = progress_shown(first);
  ASSERT_GT(first_done, 0) << first;
  ASSERT_LT(first_done, kTrials) << "the sweep ended before the first load: make it longer";
  EXPECT_NE(first.find("dashboard-e2e"), std::string::npos);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::string second = dump_dom(harness, url, "dom-2.html");
  const std::int64_t second_done = progress_shown(second);
  EXPECT_GT(second_done, first_done) << "the progress did not grow";
  EXPECT_NE(second.find("data-panel=\"skid\""), std::string::npos) << "no figure while it runs";

  // Generous: under a loaded machine the 32,000 trials take minutes, not the usual 20 s.
  ASSERT_EQ(run.wait_for(std::chrono::seconds(300)), 0) << harness.read_log("run.log");
  const std::string done = dump_dom(harness, url, "dom-3.html");
  EXPECT_EQ(progress_shown(done), kTrials);
  const auto markers = skid_markers(done);
  const auto results = harness.run_cli({"results", "1", "--db", database, "--format", "json"});
  ASSERT_EQ(results.exit_code, 0) << results.output;
  std::istringstream lines(results.output);
  std::size_t points = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    const json row = json::parse(line);
    const auto marker = markers.find(row["point"].get<std::int64_t>());
    ASSERT_NE(marker, markers.end()) << "no marker for point " << row["point"];
    // JavaScript prints a double in its shortest round-trip form: exactly equal.
    EXPECT_EQ(marker->second.skid_pct, row["skid_pct"].get<double>()) << line;
    EXPECT_EQ(marker->second.low, row["skid_ci_low"].get<double>()) << line;
    EXPECT_EQ(marker->second.high, row["skid_ci_high"].get<double>()) << line;
    ++points;
  }
  EXPECT_EQ(points, static_cast<std::size_t>(kPoints));
  EXPECT_EQ(markers.size(), points);
}

TEST(DashboardBrowser, TheStabilityMapHasACellPerPointWithItsRightmostRoot) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromium;
  RunnerHarness harness;
  const StoredExperiment stored;  // experiment 2: a 4 x 3 map of the PD rider
  DashboardProcess dashboard({"--db", stored.database()}, harness.file("dashboard.log").string());
  const std::string dom = dump_dom(
      harness, dashboard.url + "#experiment=" + std::to_string(stored.stability_id()), "dom.html");
  std::map<std::int64_t, double> cells;
  const std::regex cell(
      R"re(class="cell"[^>]*data-point="(\d+)" data-spectral-abscissa="([^"]+)")re");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), cell); it != std::sregex_iterator();
       ++it) {
    cells[std::stoll((*it)[1])] = std::stod((*it)[2]);
  }
  ASSERT_EQ(cells.size(), 12u) << dom;
  for (const auto& [point, abscissa] : cells)  // stored as -0.4 + 0.3 point
    EXPECT_NEAR(abscissa, -0.4 + 0.3 * static_cast<double>(point), 1e-12) << point;
  EXPECT_NE(dom.find("spectral_abscissa (stable: &lt; 0)"), std::string::npos);
}

}  // namespace
