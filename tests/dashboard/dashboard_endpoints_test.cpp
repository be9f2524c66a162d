// `bikeofc dashboard --db FILE`: its JSON endpoints, by real HTTP requests to the real
// binary, give what `bikeofc status --format jsonl` and `bikeofc results --format jsonl` print (one
// object a line) for the same database (stored_experiment.hpp: a trials sweep with a failed job and
// a stability map; stored_thresholds.hpp: a threshold experiment, whose fitted curves are checked
// against the model's formula), and it refuses to cancel (a database alone is read-only).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/core/stability_rate.hpp"
#include "bikeofc/spec/computation.hpp"
#include "cli_process.hpp"
#include "dashboard_process.hpp"
#include "runner_harness.hpp"
#include "stored_experiment.hpp"
#include "stored_thresholds.hpp"

// After Eigen (through stored_experiment.hpp): httplib.h brings <resolv.h>, whose `_res`
// macro breaks Eigen's parameters of that name.
#include <httplib.h>

namespace {

using nlohmann::json;

/// `bikeofc ARGS`' output, one JSON object a line, as an array.
json json_lines(const std::string& arguments) {
  const Output output = run_bikeofc(arguments);
  EXPECT_EQ(output.exit_code, 0) << output.text;
  json lines = json::array();
  std::istringstream in(output.text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(json::parse(line));
  return lines;
}

/// The caption `bikeofc plot` writes beside its figure (FILE.txt), for `arguments` (the
/// experiment and its database): the text the dashboard's views carry, plus the newline.
std::string plot_caption(const std::string& arguments, const std::filesystem::path& svg) {
  const Output plotted = run_bikeofc("plot " + arguments + " --out '" + svg.string() + "'");
  EXPECT_EQ(plotted.exit_code, 0) << plotted.text;
  std::ifstream in(svg.string() + ".txt");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class DashboardEndpoints : public ::testing::Test {
 protected:
  DashboardEndpoints()
      : dashboard_({"--db", stored_.database()}, stored_.file("dashboard.log").string()),
        client_("127.0.0.1", dashboard_.port) {}

  json get(const std::string& path, int expected_status = 200) {
    const auto response = client_.Get(path);
    EXPECT_TRUE(response) << path;
    if (!response) return nullptr;
    EXPECT_EQ(response->status, expected_status) << path << ": " << response->body;
    return json::parse(response->body);
  }

  StoredExperiment stored_;
  DashboardProcess dashboard_;
  httplib::Client client_;
};

TEST_F(DashboardEndpoints, ExperimentsAreWhatStatusPrints) {
  const json answer = get("/api/experiments");
  EXPECT_EQ(answer["experiments"],
            json_lines("status --db " + stored_.database() + " --format jsonl"));
  ASSERT_EQ(answer["experiments"].size(), 2u);
  EXPECT_EQ(answer["experiments"][0]["name"], StoredExperiment::kName);
  EXPECT_EQ(answer["experiments"][0]["results_done"], 6);
  EXPECT_TRUE(answer["experiments"][0]["eta_seconds"].is_null());
  EXPECT_NE(answer["read_only"].get<std::string>().find("read-only"), std::string::npos);
}

TEST_F(DashboardEndpoints, PointsAreWhatResultsPrints) {
  for (const std::int64_t id : {stored_.id(), stored_.stability_id()}) {
    const json answer = get("/api/experiments/" + std::to_string(id) + "/points");
    EXPECT_EQ(answer["points"], json_lines("results " + std::to_string(id) + " --db " +
                                           stored_.database() + " --format jsonl"))
        << id;
    EXPECT_EQ(answer["experiment"]["id"], id);
  }
  const json trials = get("/api/experiments/" + std::to_string(stored_.id()) + "/points");
  EXPECT_EQ(trials["experiment"]["axes"], json::array({"speed_fraction", "noise"}));
  EXPECT_EQ(trials["points"][2]["skid_pct"], 100.0);                   // point 2: both trials skid
  EXPECT_LT(trials["points"][2]["skid_ci_low"].get<double>(), 100.0);  // Wilson, not Wald
  const json map = get("/api/experiments/" + std::to_string(stored_.stability_id()) + "/points");
  EXPECT_EQ(map["experiment"]["kind"], "stability");
  EXPECT_DOUBLE_EQ(map["points"][0]["spectral_abscissa"].get<double>(), -0.4);
}

// Each view carries the caption `bikeofc plot ID` writes beside its figure: the figure's
// facts, the fixed parameters with their units and the conventions line, from the same code.
TEST_F(DashboardEndpoints, EachViewCarriesTheCaptionPlotWritesBesideItsFigure) {
  for (const std::int64_t id : {stored_.id(), stored_.stability_id()}) {
    const json answer = get("/api/experiments/" + std::to_string(id) + "/points");
    const std::string caption = plot_caption(std::to_string(id) + " --db " + stored_.database(),
                                             stored_.file("plot-" + std::to_string(id) + ".svg"));
    EXPECT_EQ(answer["caption"].get<std::string>() + "\n", caption) << id;
    EXPECT_NE(caption.find("conventions: "), std::string::npos) << caption;
  }
  const json map = get("/api/experiments/" + std::to_string(stored_.stability_id()) + "/points");
  EXPECT_NE(map["caption"].get<std::string>().find("fixed: model "), std::string::npos)
      << map["caption"];
}

TEST_F(DashboardEndpoints, ThresholdsOfAnotherKindAreRefused) {
  EXPECT_EQ(get("/api/experiments/" + std::to_string(stored_.id()) + "/thresholds", 400)["error"],
            "experiment " + std::to_string(stored_.id()) +
                " is a trials experiment: it has no thresholds");
  EXPECT_EQ(get("/api/experiments/99/thresholds", 404)["error"], "no experiment 99");
}

TEST_F(DashboardEndpoints, FailedJobsCarryTheirReason) {
  const json failures = get("/api/failures");
  ASSERT_EQ(failures["failed_jobs"].size(), 1u);
  EXPECT_EQ(failures["failed_jobs"][0]["experiment"], stored_.id());
  EXPECT_EQ(failures["failed_jobs"][0]["point"], 3);
  EXPECT_EQ(failures["failed_jobs"][0]["error"], StoredExperiment::kFailure);
  EXPECT_TRUE(failures["stuck_jobs"].is_null());
  EXPECT_TRUE(get("/api/workers")["workers"].is_null());
}

TEST_F(DashboardEndpoints, CancelIsRefusedAsReadOnly) {
  const auto response = client_.Post("/api/experiments/1/cancel");
  ASSERT_TRUE(response);
  EXPECT_EQ(response->status, 403);
  EXPECT_NE(json::parse(response->body)["error"].get<std::string>().find(stored_.database()),
            std::string::npos);
}

TEST_F(DashboardEndpoints, AnUnknownExperimentIs404) {
  EXPECT_EQ(get("/api/experiments/99/points", 404)["error"], "no experiment 99");
}

TEST_F(DashboardEndpoints, ThePageFetchesNothingButTheDashboard) {
  const auto page = client_.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  // The only absolute URL is SVG's namespace name, which is never fetched.
  std::string body = page->body;
  for (std::size_t at; (at = body.find("http://www.w3.org/2000/svg")) != std::string::npos;)
    body.erase(at, 26);
  EXPECT_EQ(body.find("http:"), std::string::npos);
  EXPECT_EQ(body.find("https:"), std::string::npos);
  EXPECT_EQ(body.find("//cdn"), std::string::npos);
  EXPECT_EQ(body.find("<script src"), std::string::npos);
}

// Every kind's view (kinds/<kind>/report/<kind>_view.js) is spliced into the served page, in
// the kinds' order, so that no kind's experiments read "this page has no view".
TEST_F(DashboardEndpoints, ThePageHasAViewOfEveryKindInTheKindsOrder) {
  const auto page = client_.Get("/");
  ASSERT_TRUE(page);
  std::size_t previous = 0;
  for (const std::string_view kind : bikeofc::spec::kind_names()) {
    const std::size_t at = page->body.find("KIND_VIEWS." + std::string(kind) + " = {");
    ASSERT_NE(at, std::string::npos) << "no view of " << kind;
    EXPECT_GT(at, previous) << kind;
    previous = at;
  }
  EXPECT_EQ(page->body.find("@BIKEOFC_KIND_VIEWS@"), std::string::npos);
}

// An experiment's page: its spec as stored, the conventions line `results` prints in its
// header, and the CSV of `results --format csv` byte for byte, as a download.
TEST_F(DashboardEndpoints, AnExperimentsSpecConventionsAndCsvAreWhatResultsHas) {
  bikeofc::storage::ResultStore store(stored_.database(), bikeofc::storage::OpenMode::read_only);
  for (const std::int64_t id : {stored_.id(), stored_.stability_id()}) {
    const std::string path = "/api/experiments/" + std::to_string(id);
    const json about = get(path);
    EXPECT_EQ(about["experiment"]["id"], id);
    EXPECT_EQ(about["spec"], json::parse(store.experiment(id)->spec_json));
    const Output table =
        run_bikeofc("results " + std::to_string(id) + " --db " + stored_.database());
    const std::string conventions = about["conventions"];
    EXPECT_EQ(conventions.rfind("conventions: ", 0), 0u) << conventions;
    EXPECT_NE(table.text.find(conventions + " (bikeofc conventions)"), std::string::npos)
        << conventions << "\n"
        << table.text;
    const auto csv = client_.Get(path + "/results.csv");
    ASSERT_TRUE(csv);
    EXPECT_EQ(csv->status, 200) << csv->body;
    EXPECT_EQ(csv->get_header_value("Content-Type"), "text/csv; charset=utf-8");
    EXPECT_EQ(csv->get_header_value("Content-Disposition"),
              "attachment; filename=\"experiment-" + std::to_string(id) + ".csv\"");
    const Output printed = run_bikeofc("results " + std::to_string(id) + " --db " +
                                       stored_.database() + " --format csv");
    ASSERT_EQ(printed.exit_code, 0) << printed.text;
    EXPECT_EQ(csv->body, printed.text) << id;
    EXPECT_GT(std::count(csv->body.begin(), csv->body.end(), '\n'), 2) << csv->body;
  }
  EXPECT_EQ(get("/api/experiments/99", 404)["error"], "no experiment 99");
  const auto missing = client_.Get("/api/experiments/99/results.csv");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST_F(DashboardEndpoints, StopsOnSigterm) {
  dashboard_.process.send_signal(SIGTERM);
  EXPECT_EQ(dashboard_.process.wait_for(std::chrono::seconds(5)), 0);
}

class DashboardThresholds : public ::testing::Test {
 protected:
  DashboardThresholds()
      : dashboard_({"--db", stored_.database()}, stored_.file("dashboard.log").string()),
        client_("127.0.0.1", dashboard_.port),
        answer_(get("/api/experiments/" + std::to_string(stored_.id()) + "/thresholds")) {}

  json get(const std::string& path) {
    const auto response = client_.Get(path);
    EXPECT_TRUE(response) << path;
    if (!response) return nullptr;
    EXPECT_EQ(response->status, 200) << path << ": " << response->body;
    return json::parse(response->body);
  }

  StoredThresholds stored_;
  DashboardProcess dashboard_;
  httplib::Client client_;
  json answer_;
};

TEST_F(DashboardThresholds, ThresholdsAreWhatResultsPrints) {
  EXPECT_EQ(
      answer_["thresholds"],
      json_lines(stored_.command("results " + std::to_string(stored_.id()) + " --format jsonl")));
  ASSERT_EQ(answer_["thresholds"].size(), 4u);
  EXPECT_EQ(answer_["thresholds"][0]["edge"], "lower");
  EXPECT_EQ(answer_["thresholds"][0]["estimate"], 0.9125);
  const json& experiment = answer_["experiment"];
  EXPECT_EQ(experiment["kind"], "threshold");
  EXPECT_EQ(experiment["axes"], json::array({"noise", "speed_fraction"}));
  const json& threshold = experiment["threshold"];
  EXPECT_EQ(threshold["stimulus"], "speed_fraction");
  EXPECT_EQ(threshold["scale"], "linear");
  EXPECT_EQ(threshold["target"], 0.5);
  // A window's edges split the range at its inside point.
  EXPECT_EQ(threshold["edges"],
            json::parse(R"([{"edge": "lower", "low": 0.9, "high": 1.0, "direction": "falling"},
                            {"edge": "upper", "low": 1.0, "high": 1.1, "direction": "rising"}])"));
}

TEST_F(DashboardThresholds, TheViewCarriesTheCaptionPlotWritesBesideItsFigure) {
  const std::string caption =
      plot_caption(stored_.command(std::to_string(stored_.id())), stored_.file("thresholds.svg"));
  EXPECT_EQ(answer_["caption"].get<std::string>() + "\n", caption);
  EXPECT_NE(caption.find("credible interval"), std::string::npos) << caption;
}

TEST_F(DashboardThresholds, LevelsAreTheStoredTrialsOfEachGridPointBinned) {
  const json& levels = answer_["levels"];
  ASSERT_EQ(levels.size(), 3u) << levels;  // only grid point 0's levels 0, 1 and 3 have trials
  const json points = get("/api/experiments/" + std::to_string(stored_.id()) + "/points")["points"];
  const double speed[] = {0.9, 0.92, 0.96};
  const int level[] = {0, 1, 3}, skids[] = {4, 2, 0};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(levels[i]["grid_point"], 0);
    EXPECT_EQ(levels[i]["level"], level[i]);
    EXPECT_NEAR(levels[i]["speed_fraction"].get<double>(), speed[i], 1e-12);
    EXPECT_EQ(levels[i]["trials"], 4);
    EXPECT_EQ(levels[i]["skids"], skids[i]);
    EXPECT_EQ(levels[i]["skid_pct"], 25.0 * skids[i]);
    // Otherwise the per-point row of `results`, the same numbers.
    json row = levels[i];
    row.erase("grid_point");
    row.erase("level");
    EXPECT_EQ(row, points[level[i]]);
  }
}

TEST_F(DashboardThresholds, CurvesAreTheFittedModelOverEachEdgesRange) {
  const json& curves = answer_["curves"];
  ASSERT_EQ(curves.size(), 4u);
  for (const json& curve : curves) {
    const bool lower = curve["edge"] == "lower";
    const json& samples = curve["samples"];
    ASSERT_EQ(samples.size(), 201u);
    const double low = lower ? 0.9 : 1.0, high = lower ? 1.0 : 1.1;
    EXPECT_NEAR(samples.front()[0].get<double>(), low, 1e-15);
    EXPECT_NEAR(samples.back()[0].get<double>(), high, 1e-15);
    // The model (docs/ADAPTIVE.md), written out: logistic, target 0.5 (so F^-1 = 0), lapse
    // 0.01 at both ends, slope 40 per edge range, the stored threshold at 0.9125 / 1.0375;
    // a lower edge falls.
    const double threshold = ((lower ? 0.9125 : 1.0375) - low) / (high - low);
    const double sign = lower ? -1.0 : 1.0;
    for (const json& sample : samples) {
      const double u = (sample[0].get<double>() - low) / (high - low);
      const double expected = 0.01 + 0.98 / (1.0 + std::exp(-sign * 40.0 * (u - threshold)));
      EXPECT_NEAR(sample[1].get<double>(), expected, 1e-12) << curve["edge"] << " u = " << u;
    }
  }
}

// A boundary experiment run by `bikeofc run` (the SDP's rider A, two steering delays, a
// 17 x 17 lattice each): its endpoint gives the rows of `results --format json` and the
// analysed points as `plot` draws them; other kinds' experiments are refused.
TEST(DashboardBoundaries, BoundariesAreWhatResultsPrintsWithEveryAnalysedPoint) {
  bikeofc::testing::RunnerHarness harness;
  const std::string database = harness.file("boundary.db").string();
  const std::string spec = harness.write_file("spec.json", R"({"name": "plane", "kind": "boundary",
      "model": "sdp", "dt": 0.005,
      "parameters": {"controller": "pd_delay", "subject": "A", "speed": 2.0},
      "sweep": {"tau3": [0.2, 0.3]},
      "boundary": {"x": {"parameter": "kb1", "range": [0, 30]},
                   "y": {"parameter": "kb2", "range": [0, 10]}, "coarse_points": 9,
                   "levels": 1}})");
  const auto run = harness.run_cli({"run", spec, "--db", database, "--domain",
                                    std::to_string(harness.domain()), "--workers", "1", "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  DashboardProcess dashboard({"--db", database}, harness.file("dashboard.log").string());
  httplib::Client client("127.0.0.1", dashboard.port);
  const auto response = client.Get("/api/experiments/1/boundaries");
  ASSERT_TRUE(response);
  ASSERT_EQ(response->status, 200) << response->body;
  const json answer = json::parse(response->body);
  const auto results = harness.run_cli({"results", "1", "--db", database, "--format", "jsonl"});
  json rows = json::array();
  std::istringstream in(results.output);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(json::parse(line));
  EXPECT_EQ(answer["boundaries"], rows);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(answer["experiment"]["kind"], "boundary");
  // The plane's axes with their units as the parameter registry has them (the stability maps'
  // axis labels give the same: m^2/s^2 and m^2/s).
  const std::string kb1_unit(bikeofc::core::find_parameter("kb1")->unit);
  const std::string kb2_unit(bikeofc::core::find_parameter("kb2")->unit);
  EXPECT_EQ(kb1_unit, "m^2/s^2");
  EXPECT_EQ(kb2_unit, "m^2/s");
  EXPECT_EQ(answer["experiment"]["boundary"], json({{"x", "kb1"},
                                                    {"y", "kb2"},
                                                    {"x_range", {0, 30}},
                                                    {"y_range", {0, 10}},
                                                    {"x_unit", kb1_unit},
                                                    {"y_unit", kb2_unit}}));
  // And the caption `plot` writes beside the boundary figure, with the fixed parameters.
  EXPECT_EQ(answer["caption"].get<std::string>() + "\n",
            plot_caption("1 --db " + database, harness.file("boundary.svg")));
  EXPECT_NE(answer["caption"].get<std::string>().find(
                "fixed: model sdp, controller pd_delay, speed 2.0 m/s, subject A, dt 0.005 s"),
            std::string::npos)
      << answer["caption"];
  // Every analysed point once, at its sweep point's coordinates, per grid point.
  bikeofc::storage::ResultStore store(database, bikeofc::storage::OpenMode::read_only);
  const auto analyses = store.stored_analyses(1);
  const auto points = store.point_stabilities(1);
  ASSERT_EQ(answer["samples"].size(), analyses.size());
  std::size_t k = 0;
  for (const auto& [point, analysis] : analyses) {
    const json& sample = answer["samples"][k++];
    EXPECT_EQ(sample["grid_point"], point / (17 * 17));
    EXPECT_EQ(sample["x"], points[static_cast<std::size_t>(point)].values["kb1"]);
    EXPECT_EQ(sample["y"], points[static_cast<std::size_t>(point)].values["kb2"]);
    EXPECT_EQ(sample["stable"], bikeofc::core::stability_rate(analysis) < 0.0);
  }
  const auto other = client.Get("/api/experiments/99/boundaries");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 404);
}

TEST_F(DashboardEndpoints, BoundariesOfAnotherKindAreRefused) {
  EXPECT_EQ(get("/api/experiments/" + std::to_string(stored_.id()) + "/boundaries", 400)["error"],
            "experiment " + std::to_string(stored_.id()) +
                " is a trials experiment: it has no boundaries");
}

TEST(DashboardCommand, AMissingDatabaseIsNamed) {
  const Output output = run_bikeofc("dashboard --db /nonexistent/x.db --port 0");
  EXPECT_EQ(output.exit_code, 1) << output.text;
  EXPECT_NE(output.text.find("/nonexistent/x.db"), std::string::npos) << output.text;
}

}  // namespace
