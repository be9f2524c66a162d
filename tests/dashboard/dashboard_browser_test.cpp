// The dashboard's page in headless Chromium (Debian's package) while `bikeofc run` runs a
// sweep: the page loads, the running experiment's progress grows between two loads, and once
// the sweep is done the figure's markers carry the numbers `bikeofc results --format jsonl`
// prints. The same for a threshold experiment's rounds: its panels appear while it runs, and
// at the end each threshold's marker carries the numbers of `results --format jsonl` and each
// level's marker the counts of its stored trials. The runs have their own DDS domain and
// directory (RunnerHarness); every child process is killed when the test ends, however it
// ends. And over a source written for the test, how the page shows what the store does not
// give yet: a threshold row's "range" (an estimate pinned at an end of its range) and an
// experiment of a kind the page has no view of. Skips, saying why, without chromium.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/core/stability_rate.hpp"
#include "bikeofc/dashboard/dashboard_server.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "chromium.hpp"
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

constexpr const char* kNoChromiumForTheBrowserTest =
    "chromium is not installed (scripts/setup installs it): the dashboard's browser test "
    "cannot run";

TEST(DashboardBrowser, ShowsARunningSweepAndItsFigureMatchesResults) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromiumForTheBrowserTest;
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
  const auto results = harness.run_cli({"results", "1", "--db", database, "--format", "jsonl"});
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
  if (!have_chromium()) GTEST_SKIP() << kNoChromiumForTheBrowserTest;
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

// Both edges of the SDP's speed window at one noise level, in rounds of 40 trials of 120 s
// per edge up to 1600 each (an interval width it cannot reach first): 40 rounds, a run of
// some 10 s on one worker, long enough for a page load between rounds.
constexpr const char* kThresholdSpec = R"({"name": "dashboard-threshold-e2e", "kind": "threshold",
  "model": "sdp", "duration": 120, "dt": 0.005, "seed": 5,
  "parameters": {"noise": 0.01, "damping": "literal"},
  "threshold": {"stimulus": "speed_fraction", "range": [0.9, 1.1], "levels": 21, "target": 0.5,
                "window": {"inside": 1.0}, "interval_width": 0.0001, "trial_budget": 1600,
                "round_size": 40}})";

struct ThresholdMarker {
  std::string status;
  double estimate, low, high;
  std::int64_t trials, rounds;
};

/// The threshold markers by (grid point, edge).
std::map<std::pair<std::int64_t, std::string>, ThresholdMarker> threshold_markers(
    const std::string& dom) {
  std::map<std::pair<std::int64_t, std::string>, ThresholdMarker> markers;
  const std::regex marker(
      R"re(class="threshold"[^>]* data-grid-point="(\d+)" data-edge="(\w+)" data-estimate="([^"]+)" )re"
      R"re(data-interval-low="([^"]+)" data-interval-high="([^"]+)" data-status="(\w+)" )re"
      R"re(data-trials="(\d+)" data-rounds="(\d+)")re");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), marker); it != std::sregex_iterator();
       ++it) {
    markers[{std::stoll((*it)[1]), (*it)[2]}] = {(*it)[6],
                                                 std::stod((*it)[3]),
                                                 std::stod((*it)[4]),
                                                 std::stod((*it)[5]),
                                                 std::stoll((*it)[7]),
                                                 std::stoll((*it)[8])};
  }
  return markers;
}

struct LevelMarker {
  double stimulus;
  std::int64_t trials, skids;
};

/// The level markers by point.
std::map<std::int64_t, LevelMarker> level_markers(const std::string& dom) {
  std::map<std::int64_t, LevelMarker> markers;
  const std::regex marker(
      R"re(class="level"[^>]* data-point="(\d+)" data-stimulus="([^"]+)" data-trials="(\d+)" )re"
      R"re(data-skids="(\d+)")re");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), marker); it != std::sregex_iterator();
       ++it) {
    markers[std::stoll((*it)[1])] = {std::stod((*it)[2]), std::stoll((*it)[3]),
                                     std::stoll((*it)[4])};
  }
  return markers;
}

/// `bikeofc ARGS`' JSON lines.
std::vector<json> json_lines(RunnerHarness& harness, const std::vector<std::string>& args) {
  const auto result = harness.run_cli(args);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  std::vector<json> lines;
  std::istringstream in(result.output);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(json::parse(line));
  return lines;
}

TEST(DashboardBrowser, AThresholdRunsFigureMatchesResultsAndItsTrials) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromiumForTheBrowserTest;
  RunnerHarness harness;
  const std::string database = harness.file("run.db").string();
  auto& run =
      harness.start_cli({"run", harness.write_file("spec.json", kThresholdSpec), "--db", database,
                         "--domain", std::to_string(harness.domain()), "--workers", "1", "--quiet"},
                        "run.log");
  ASSERT_TRUE(bikeofc::testing::wait_until(
      [&] { return bikeofc::testing::stored_trials(database, 1) > 0; }, std::chrono::seconds(30)))
      << harness.read_log("run.log");
  // The first round's thresholds stored: the run is under way.
  ASSERT_TRUE(bikeofc::testing::wait_until(
      [&] {
        return !json_lines(harness, {"results", "1", "--db", database, "--format", "jsonl"})
                    .empty();
      },
      std::chrono::seconds(60)))
      << harness.read_log("run.log");
  DashboardProcess dashboard({"--db", database}, harness.file("dashboard.log").string());
  const std::string url = dashboard.url + "#experiment=1";
  // While it runs: the grid point's panel, its thresholds still running.
  const std::string running = dump_dom(harness, url, "dom-running.html");
  EXPECT_NE(running.find("dashboard-threshold-e2e"), std::string::npos);
  const auto while_running = threshold_markers(running);
  ASSERT_EQ(while_running.size(), 2u) << running;
  for (const auto& [key, marker] : while_running)
    ASSERT_EQ(marker.status, "running") << key.second << ": the run ended before the first load";

  ASSERT_EQ(run.wait_for(std::chrono::seconds(300)), 0) << harness.read_log("run.log");
  const std::string done = dump_dom(harness, url, "dom-done.html");
  const auto thresholds = threshold_markers(done);
  const std::vector<json> rows =
      json_lines(harness, {"results", "1", "--db", database, "--format", "jsonl"});
  ASSERT_EQ(rows.size(), 2u);  // the window's two edges
  for (const json& row : rows) {
    const auto marker =
        thresholds.find({row["grid_point"].get<std::int64_t>(), row["edge"].get<std::string>()});
    ASSERT_NE(marker, thresholds.end()) << "no marker for " << row.dump();
    // JavaScript prints a double in its shortest round-trip form: exactly equal.
    EXPECT_EQ(marker->second.estimate, row["estimate"].get<double>()) << row.dump();
    EXPECT_EQ(marker->second.low, row["interval_low"].get<double>()) << row.dump();
    EXPECT_EQ(marker->second.high, row["interval_high"].get<double>()) << row.dump();
    EXPECT_EQ(marker->second.status, row["status"].get<std::string>()) << row.dump();
    EXPECT_EQ(marker->second.trials, row["trials"].get<std::int64_t>()) << row.dump();
    // The figure followed the rounds that landed after the first load.
    EXPECT_GT(marker->second.rounds, while_running.at(marker->first).rounds) << row.dump();
  }
  EXPECT_EQ(thresholds.size(), rows.size());
  // Its progress is the rounds and their outcome, never a share of the trial budget.
  std::int64_t rounds = 0, converged = 0, spent = 0;
  for (const json& row : rows) {
    rounds = std::max(rounds, row["rounds"].get<std::int64_t>());
    converged += row["status"] == "converged" ? 1 : 0;
    spent += row["status"] == "budget_spent" ? 1 : 0;
  }
  std::string state = "round " + std::to_string(rounds) + " · " + std::to_string(converged) +
                      "/2 thresholds converged";
  if (spent > 0) state += " · " + std::to_string(spent) + " budget spent";
  EXPECT_NE(done.find(state), std::string::npos) << state << "\n" << done;
  std::smatch work;
  ASSERT_TRUE(
      std::regex_search(done, work, std::regex(R"re(<td class="text work-done">([^<]*)</td>)re")));
  EXPECT_EQ(work[1].str().find('%'), std::string::npos) << work[1];
  // One fitted curve per threshold, of the plot's 201 samples.
  const std::regex curve(R"re(<polyline class="curve" data-edge="(\w+)" data-samples="(\d+)")re");
  std::vector<std::string> curves;
  for (auto it = std::sregex_iterator(done.begin(), done.end(), curve);
       it != std::sregex_iterator(); ++it) {
    curves.push_back((*it)[1]);
    EXPECT_EQ((*it)[2], "201") << (*it)[1];
  }
  EXPECT_EQ(curves, (std::vector<std::string>{"lower", "upper"}));

  // Each level's marker: the counts and stimulus value of its stored trials.
  std::map<std::int64_t, LevelMarker> counted;
  for (const json& trial :
       json_lines(harness, {"results", "1", "--db", database, "--trials", "--format", "jsonl"})) {
    auto& level = counted[trial["point"].get<std::int64_t>()];
    level.stimulus = trial["speed_fraction"].get<double>();
    ++level.trials;
    if (trial["skid"].get<bool>()) ++level.skids;
  }
  const auto levels = level_markers(done);
  ASSERT_EQ(levels.size(), counted.size());
  for (const auto& [point, expected] : counted) {
    const auto marker = levels.find(point);
    ASSERT_NE(marker, levels.end()) << "no marker for point " << point;
    EXPECT_EQ(marker->second.stimulus, expected.stimulus) << point;
    EXPECT_EQ(marker->second.trials, expected.trials) << point;
    EXPECT_EQ(marker->second.skids, expected.skids) << point;
  }
}

// [W]'s rider A on the SDP in the (kb1, kb2) plane: one boundary, a 9-point coarse grid refined
// twice (a 33 x 33 lattice), a run of a few seconds on one worker.
constexpr const char* kBoundarySpec = R"({"name": "dashboard-boundary-e2e", "kind": "boundary",
  "model": "sdp", "dt": 0.005,
  "parameters": {"controller": "pd_delay", "subject": "A", "speed": 2.0},
  "boundary": {"x": {"parameter": "kb1", "range": [0, 30]},
               "y": {"parameter": "kb2", "range": [0, 10]}, "coarse_points": 9, "levels": 2}})";

TEST(DashboardBrowser, ABoundarysPolylinesAndAnalysedPointsAreTheStoredOnes) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromiumForTheBrowserTest;
  RunnerHarness harness;
  const std::string database = harness.file("run.db").string();
  const auto run =
      harness.run_cli({"run", harness.write_file("spec.json", kBoundarySpec), "--db", database,
                       "--domain", std::to_string(harness.domain()), "--workers", "1", "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  DashboardProcess dashboard({"--db", database}, harness.file("dashboard.log").string());
  const std::string dom = dump_dom(harness, dashboard.url + "#experiment=1", "dom.html");
  const std::vector<json> rows =
      json_lines(harness, {"results", "1", "--db", database, "--format", "jsonl"});
  ASSERT_EQ(rows.size(), 1u);
  const json& row = rows.front();
  ASSERT_EQ(row["status"], "done");
  // Every stored polyline, with its vertices, and no other.
  std::vector<std::size_t> drawn;
  const std::regex polyline(
      R"re(<polyline class="boundary"[^>]*data-grid-point="0" data-line="(\d+)" data-vertices="(\d+)")re");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), polyline);
       it != std::sregex_iterator(); ++it) {
    EXPECT_EQ(std::stoul((*it)[1]), drawn.size());
    drawn.push_back(std::stoul((*it)[2]));
  }
  std::vector<std::size_t> stored;
  for (const json& line : row["polylines"]) stored.push_back(line.size());
  ASSERT_FALSE(stored.empty()) << "rider A's SDP map has a stable band";
  EXPECT_EQ(drawn, stored) << dom;
  // One marker per analysed point, stable as its stored rate says.
  std::int64_t stable = 0;
  {
    bikeofc::storage::ResultStore store(database, bikeofc::storage::OpenMode::read_only);
    for (const auto& [point, analysis] : store.stored_analyses(1))
      stable += bikeofc::core::stability_rate(analysis) < 0.0 ? 1 : 0;
  }
  const std::regex sample(R"re(<circle class="sample"[^>]*data-stable="(true|false)")re");
  std::int64_t samples = 0, stable_samples = 0;
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), sample); it != std::sregex_iterator();
       ++it) {
    ++samples;
    stable_samples += (*it)[1] == "true" ? 1 : 0;
  }
  EXPECT_EQ(samples, row["evaluations"].get<std::int64_t>());
  EXPECT_EQ(stable_samples, stable);
  EXPECT_GT(stable, 0);
  EXPECT_NE(dom.find("<td>33 x 33</td>"), std::string::npos) << dom;
  // Its progress: the levels traced, not a share of the lattice's budget.
  EXPECT_NE(dom.find("level 2 of 2 · 1/1 boundaries traced"), std::string::npos) << dom;
  // The plane's axes with the parameters' units, as the registry (and the stability maps'
  // labels) give them: kb1 [m^2/s^2], kb2 [m^2/s].
  for (const auto& [axis, name] : {std::pair<const char*, const char*>{"x-label", "kb1"},
                                   std::pair<const char*, const char*>{"y-label", "kb2"}}) {
    const std::string label =
        std::string(name) + " [" + std::string(bikeofc::core::find_parameter(name)->unit) + "]";
    const std::regex text(std::string("<text class=\"") + axis + "\"[^>]*>([^<]*)</text>");
    std::smatch found;
    ASSERT_TRUE(std::regex_search(dom, found, text)) << axis << " in " << dom;
    EXPECT_EQ(found[1].str(), label);
  }
  // Its caption under the figure: the one `bikeofc plot` writes beside the boundary figure.
  const std::string figure = harness.file("boundary.svg").string();
  const auto plotted = harness.run_cli({"plot", "1", "--db", database, "--out", figure});
  ASSERT_EQ(plotted.exit_code, 0) << plotted.output;
  std::ifstream sidecar(figure + ".txt");
  std::string caption;
  std::getline(sidecar, caption);
  EXPECT_NE(caption.find("stability analyses on a 33 x 33 lattice"), std::string::npos) << caption;
  EXPECT_NE(dom.find("<p id=\"figure-caption\" class=\"facts\">" + caption + "</p>"),
            std::string::npos)
      << caption << " in " << dom;
}

// Experiment 1 a threshold experiment whose lower edge is pinned below its range and whose
// upper edge has no "range" (as the store writes rows today); experiment 2 of a kind the
// page does not know.
class ScriptedThresholdSource : public bikeofc::dashboard::DashboardSource {
 public:
  json experiments() override {
    return json::array({experiment(1, "threshold"), experiment(2, "oracle")});
  }
  json workers() override { return nullptr; }
  json failures() override { return {{"failed_jobs", json::array()}, {"stuck_jobs", nullptr}}; }
  std::optional<json> points(std::int64_t) override { return std::nullopt; }
  std::vector<std::string> kind_views() const override { return {"thresholds", "boundaries"}; }
  std::optional<json> kind_view(const std::string& view, std::int64_t id) override {
    if (view != "thresholds" || id != 1) return std::nullopt;
    json about = experiment(1, "threshold");
    about["axes"] = json::array({"speed_fraction"});
    about["threshold"] = json::parse(R"({"stimulus": "speed_fraction", "low": 0.9, "high": 1.1,
        "scale": "linear", "levels": 11, "link": "logistic", "target": 0.5, "credibility": 0.95,
        "edges": [{"edge": "lower", "low": 0.9, "high": 1.0, "direction": "falling"},
                  {"edge": "upper", "low": 1.0, "high": 1.1, "direction": "rising"}]})");
    const json rows = json::parse(R"([
        {"grid_point": 0, "stimulus": "speed_fraction", "edge": "lower", "status": "converged",
         "estimate": 0.90021, "interval_low": 0.9, "interval_high": 0.90047, "credibility": 0.95,
         "trials": 48, "skids": 0, "rounds": 3, "range": "below"},
        {"grid_point": 0, "stimulus": "speed_fraction", "edge": "upper", "status": "running",
         "estimate": 1.0375, "interval_low": 1.03, "interval_high": 1.045, "credibility": 0.95,
         "trials": 48, "skids": 20, "rounds": 3}])");
    return json{{"experiment", about},
                {"thresholds", rows},
                {"levels", json::array()},
                {"curves", json::array()}};
  }
  std::optional<std::string> read_only_reason() const override { return "read-only: a test"; }
  json cancel(std::int64_t) override { throw std::invalid_argument("read-only"); }

 private:
  static json experiment(std::int64_t id, const std::string& kind) {
    return {{"id", id},
            {"name", "scripted-" + kind},
            {"status", "running"},
            {"kind", kind},
            {"results", "trials"},
            {"results_done", 96},
            {"results_total", 200},
            {"results_failed", 0},
            {"rate", nullptr},
            {"eta_seconds", nullptr},
            {"workers", nullptr},
            {"message", ""}};
  }
};

TEST(DashboardBrowser, APinnedThresholdReadsBelowItsRangeAndAnUnknownKindSaysSo) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromiumForTheBrowserTest;
  RunnerHarness harness;
  ScriptedThresholdSource source;
  bikeofc::dashboard::DashboardServer server(source, "127.0.0.1", 0);
  std::thread serving([&server] { server.serve(); });
  const std::string pinned = dump_dom(harness, server.url() + "#experiment=1", "dom-1.html");
  const std::string unknown = dump_dom(harness, server.url() + "#experiment=2", "dom-2.html");
  server.stop();
  serving.join();
  // The table and the panel say where the estimate lies, not its number; its marker is open.
  EXPECT_NE(pinned.find("<td>below 0.90047</td>"), std::string::npos) << pinned;
  EXPECT_NE(pinned.find("lower edge: below 0.90047 [0.9, 0.90047]"), std::string::npos) << pinned;
  EXPECT_EQ(pinned.find("0.90021</td>"), std::string::npos);
  EXPECT_NE(pinned.find(R"(fill="#fff" stroke="#000" stroke-width="1.5" data-grid-point="0" )"
                        R"(data-edge="lower")"),
            std::string::npos);
  // A row without "range" shows its estimate.
  EXPECT_NE(pinned.find("<td>1.0375</td>"), std::string::npos);
  EXPECT_NE(unknown.find("this page has no view of \"oracle\" experiments"), std::string::npos)
      << unknown;
}

}  // namespace
