// The dashboard's pages for real studies, in headless Chromium driven by a probe script
// (page_probe.hpp) over databases made by the store: an experiment's page (figures as wide
// as the page, every series named in full in its legend and toggled by a click, every marker
// with its values on hover, nothing clipped, its spec, fixed parameters and conventions, the
// CSV of `bikeofc results --format csv`, a PNG of the figure as drawn and its caption as
// `bikeofc plot` writes it beside its figure); the list of the 67
// experiments of bdp-sensitivity.json (compact, filtered, sorted, each opening its page near
// the top); adaptive experiments' progress as rounds and convergence, never a share of a
// budget. Skips, saying why, without chromium.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "bikeofc/dashboard/dashboard_server.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "chromium.hpp"
#include "dashboard_process.hpp"
#include "page_probe.hpp"
#include "runner_harness.hpp"

namespace {

using bikeofc::testing::RunnerHarness;
using nlohmann::json;

constexpr const char* kNoChromiumForThePageTests =
    "chromium is not installed (scripts/setup installs it): the dashboard's page tests cannot "
    "run";

// Six series with long labels (two axes besides the first), as in a delay study: 4 x 2 x 3
// points of 20 trials; skids from none to all, so that intervals reach both ends of panel A,
// and the largest lean at the last point, the top of panel B.
constexpr const char* kSixSeries = R"({"name": "delays-by-compensation-and-noise", "model": "sdp",
  "trials": 20, "duration": 5, "dt": 0.01, "seed": 7, "combine": "grid",
  "parameters": {"damping": "literal"},
  "sweep": [{"motor_delay": [0, 0.1, 0.2, 0.3]}, {"delay_compensation": ["naive", "predictive"]},
            {"noise": [0.015, 0.03, 0.045]}]})";

struct SixSeriesDatabase {
  explicit SixSeriesDatabase(const RunnerHarness& harness) : path(harness.file("six.db").string()) {
    bikeofc::storage::ResultStore store(path);
    const auto spec = bikeofc::spec::parse_experiment(json::parse(kSixSeries));
    id = store.create_experiment(spec, "0.2.0");
    std::vector<bikeofc::storage::StoredTrial> trials;
    for (std::int64_t point = 0; point < spec.point_count(); ++point) {
      const std::int64_t delay = point / 6;  // motor_delay is the slowest axis
      for (std::int64_t trial = 0; trial < 20; ++trial) {
        bikeofc::storage::StoredTrial t;
        t.experiment_id = id;
        t.point = point;
        t.trial = trial;
        t.seed = static_cast<std::uint64_t>(100 * point + trial + 1);
        // Skids: none at delay 0, all at 0.3; the series differ in between.
        t.result.skid = trial < (delay * 20 * (1 + point % 6)) / 18;
        t.result.rms_cog_lean = 0.02 + 0.01 * static_cast<double>(point) + 0.0005 * trial;
        t.result.max_curvature = 0.1;
        t.result.intervals = 500;
        t.worker = "worker-a";
        t.core_version = "0.2.0";
        trials.push_back(t);
      }
    }
    store.insert_trials(trials);
    store.set_status(id, bikeofc::storage::ExperimentStatus::done, "");
  }
  std::string path;
  std::int64_t id = 0;
};

/// `bikeofc results ARGS --db DATABASE` as it prints them.
std::string results_output(RunnerHarness& harness, const std::vector<std::string>& args,
                           const std::string& database) {
  std::vector<std::string> argv{"results"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--db", database});
  const auto result = harness.run_cli(argv);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return result.output;
}

// What Chromium laid out: every text of the figure inside its SVG, every marker and interval
// inside its panel's frame, the legend's entries, the panels' widths, the markers' hover
// texts; then a click on the first legend entry and one more, with a PNG of the figure after
// each; and the page's facts and its CSV link, fetched.
constexpr const char* kExperimentPageProbe = R"js(
const figures = document.getElementById("figures");
const within = (inner, outer) => inner.left >= outer.left - 0.5 && inner.right <= outer.right + 0.5 &&
                                 inner.top >= outer.top - 0.5 && inner.bottom <= outer.bottom + 0.5;
const clipped = [];
for (const svg of figures.querySelectorAll("svg")) {
  const box = svg.getBoundingClientRect();
  for (const text of svg.querySelectorAll("text"))
    if (!within(text.getBoundingClientRect(), box)) clipped.push(text.textContent);
}
const outside = [];
for (const panel of figures.querySelectorAll("svg.panel[data-panel=skid], svg.panel[data-panel=lean]")) {
  const frame = panel.querySelector("rect.frame").getBoundingClientRect();
  for (const item of panel.querySelectorAll(".marker, line.interval"))
    if (!within(item.getBoundingClientRect(), frame)) outside.push(panel.dataset.panel + " " + (item.dataset.point || "interval"));
}
const legend = [...figures.querySelectorAll("svg[data-panel=legend] g.legend-entry")];
const titles = {};
for (const m of figures.querySelectorAll("svg[data-panel=skid] .marker")) titles[m.dataset.point] = m.querySelector("title").textContent;
const count = () => figures.querySelectorAll("svg[data-panel=skid] .marker").length;
// The PNG as the download button makes it: its bytes (base64) and, decoded by the browser,
// how many of its pixels have each series' colour exactly.
async function png() {
  const blob = await figurePng(1);
  const bytes = new Uint8Array(await blob.arrayBuffer());
  let binary = "";
  for (const b of bytes) binary += String.fromCharCode(b);
  const bitmap = await createImageBitmap(blob);
  const canvas = document.createElement("canvas");
  canvas.width = bitmap.width; canvas.height = bitmap.height;
  const context = canvas.getContext("2d");
  context.drawImage(bitmap, 0, 0);
  const pixels = context.getImageData(0, 0, bitmap.width, bitmap.height).data;
  const colours = COLOURS.slice(0, 6).map(c => [1, 3, 5].map(i => parseInt(c.substr(i, 2), 16)));
  const counts = colours.map(() => 0);
  for (let i = 0; i < pixels.length; i += 4)
    colours.forEach(([r, g, b], k) => { if (pixels[i] === r && pixels[i + 1] === g && pixels[i + 2] === b) ++counts[k]; });
  let right = 0, bottom = 0;
  const origin = figures.getBoundingClientRect();
  for (const svg of figures.querySelectorAll("svg")) {
    const r = svg.getBoundingClientRect();
    right = Math.max(right, r.right - origin.left); bottom = Math.max(bottom, r.bottom - origin.top);
  }
  return {base64: btoa(binary), width: bitmap.width, height: bitmap.height, counts,
          figure_width: Math.ceil(right), figure_height: Math.ceil(bottom)};
}
const shown = await png();
const before = count();
legend[0].dispatchEvent(new MouseEvent("click", {bubbles: true}));
const firstHidden = figures.querySelector("svg[data-panel=legend] g.legend-entry[data-series='0']").dataset.hidden;
const afterHide = count();
const seriesLeft = [...figures.querySelectorAll("svg[data-panel=skid] g.series")].map(g => g.dataset.label);
const hiddenPng = await png();
figures.querySelector("svg[data-panel=legend] g.legend-entry[data-series='0']").dispatchEvent(new MouseEvent("click", {bubbles: true}));
const afterShow = count();
const csvLink = document.getElementById("download-csv").getAttribute("href");
return {
  clipped, outside, titles, before, afterHide, afterShow, firstHidden, seriesLeft,
  legend: legend.map(g => ({label: g.dataset.label, text: g.querySelector("text").textContent})),
  widths: [...figures.querySelectorAll("svg.panel")].map(s => s.width.baseVal.value),
  figuresWidth: figures.clientWidth,
  leanLabel: figures.querySelector("svg[data-panel=lean] text.y-label").textContent,
  figureTop: figures.getBoundingClientRect().top,
  listHidden: document.getElementById("list-view").hidden,
  state: document.getElementById("experiment-state").textContent,
  fixed: document.getElementById("fixed-parameters").textContent,
  conventions: document.getElementById("conventions").textContent,
  spec: JSON.parse(document.getElementById("spec").textContent),
  csvLink, csv: await (await fetch(csvLink)).text(),
  caption: document.getElementById("figure-caption").textContent,
  captionButton: document.getElementById("download-caption").textContent,
  captionFile: await captionFile().text(),
  shown, hiddenPng};
)js";

/// The bytes of base64 text.
std::string from_base64(const std::string& text) {
  static const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  unsigned buffer = 0;
  int bits = 0;
  for (const char c : text) {
    const auto value = alphabet.find(c);
    if (value == std::string::npos) continue;  // '=' padding
    buffer = (buffer << 6) | static_cast<unsigned>(value);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<char>((buffer >> bits) & 0xff));
    }
  }
  return bytes;
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

TEST(DashboardPage, AnExperimentsPageNamesEverySeriesTogglesThemAndClipsNothing) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromiumForThePageTests;
  RunnerHarness harness;
  const SixSeriesDatabase database(harness);
  DashboardProcess dashboard({"--db", database.path}, harness.file("dashboard.log").string());
  PageProbe probe(dashboard.port, probe_script(kExperimentPageProbe));
  const std::string id = std::to_string(database.id);
  const json page = probe.run(harness, "#experiment=" + id, "page.html", 1400, 1000, 8000);
  ASSERT_FALSE(page.is_null()) << harness.read_log("page.html");
  ASSERT_FALSE(page.contains("probe_error")) << page.dump(2);

  // Every series named in full, in the order of the sweep.
  std::vector<std::string> labels;
  for (const char* compensation : {"naive", "predictive"})
    for (const char* noise : {"0.015", "0.03", "0.045"})
      labels.push_back(std::string("delay_compensation = ") + compensation + ", noise = " + noise);
  ASSERT_EQ(page["legend"].size(), labels.size()) << page["legend"].dump();
  for (std::size_t k = 0; k < labels.size(); ++k) {
    EXPECT_EQ(page["legend"][k]["label"], labels[k]);
    EXPECT_EQ(page["legend"][k]["text"], labels[k]);
  }
  // Nothing clipped: every text inside its SVG, markers and intervals inside their frames
  // (panel B's highest point included), and a measure's name on panel B's y axis.
  EXPECT_EQ(page["clipped"], json::array()) << page["clipped"].dump();
  EXPECT_EQ(page["outside"], json::array()) << page["outside"].dump();
  EXPECT_EQ(page["leanLabel"], "RMS CoG lean [rad]");
  // The two panels share the page's width, side by side: no fixed 560 px.
  ASSERT_EQ(page["widths"].size(), 2u);
  const double half = (page["figuresWidth"].get<double>() - 16) / 2;
  for (const auto& width : page["widths"]) {
    EXPECT_NEAR(width.get<double>(), std::floor(half), 1.0);
    EXPECT_GT(width.get<double>(), 600);
  }
  EXPECT_TRUE(page["listHidden"].get<bool>());
  EXPECT_LT(page["figureTop"].get<double>(), 400) << "the figure starts far down the page";

  // Hover: each marker's title holds its values, as `results` has them.
  const json rows = json::parse(results_output(harness, {id, "--format", "json"}, database.path));
  ASSERT_EQ(rows.size(), 24u);
  for (const json& row : rows) {
    const std::string title = page["titles"].value(std::to_string(row["point"].get<int>()), "");
    char skid[64];
    std::snprintf(skid, sizeof skid, "skid %.1f%% [%.1f, %.1f] of 20 trials",
                  row["skid_pct"].get<double>(), row["skid_ci_low"].get<double>(),
                  row["skid_ci_high"].get<double>());
    EXPECT_NE(title.find(skid), std::string::npos) << title << " / " << skid;
    EXPECT_NE(title.find("noise = " + row["noise"].dump()), std::string::npos) << title;
  }
  // A click on the first legend entry hides its series (4 points) in the figure, and its
  // PNG; another click shows it again.
  EXPECT_EQ(page["before"], 24);
  EXPECT_EQ(page["firstHidden"], "true");
  EXPECT_EQ(page["afterHide"], 20);
  EXPECT_EQ(page["seriesLeft"].size(), 5u);
  EXPECT_EQ(page["seriesLeft"][0], labels[1]);
  EXPECT_EQ(page["afterShow"], 24);

  // The PNG: the figure as drawn, every series in its colour; without the hidden one's.
  for (const char* which : {"shown", "hiddenPng"}) {
    const json& png = page[which];
    const std::string bytes = from_base64(png["base64"].get<std::string>());
    ASSERT_GT(bytes.size(), 24u) << which;
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << which;
    EXPECT_EQ(bytes.substr(12, 4), "IHDR");
    EXPECT_EQ(big_endian(bytes, 16), png["figure_width"].get<std::uint32_t>()) << which;
    EXPECT_EQ(big_endian(bytes, 20), png["figure_height"].get<std::uint32_t>()) << which;
    EXPECT_EQ(png["width"], png["figure_width"]);
    for (std::size_t k = 1; k < 6; ++k) EXPECT_GT(png["counts"][k].get<int>(), 20) << which << k;
  }
  EXPECT_GT(page["shown"]["counts"][0].get<int>(), 20);
  EXPECT_EQ(page["hiddenPng"]["counts"][0].get<int>(), 0) << "the hidden series is in the PNG";

  // The page's facts: what is held fixed, the conventions as `results` names them, the spec.
  const std::string fixed = page["fixed"];
  for (const char* fact :
       {"model sdp", "20 trials per point", "duration 5 s", "dt 0.01 s", "seed 7",
        "damping = literal", "motor_delay × delay_compensation × noise"})
    EXPECT_NE(fixed.find(fact), std::string::npos) << fixed << " lacks " << fact;
  const std::string table = results_output(harness, {id}, database.path);
  const auto conventions = table.find("conventions:");
  ASSERT_NE(conventions, std::string::npos) << table;
  const std::string line =
      table.substr(conventions, table.find(" (bikeofc", conventions) - conventions);
  EXPECT_EQ(page["conventions"].get<std::string>().rfind(line, 0), 0u)
      << page["conventions"] << " / " << line;
  EXPECT_EQ(page["spec"], json::parse(kSixSeries));
  // The CSV the link downloads: byte for byte what `results --format csv` prints.
  EXPECT_EQ(page["csvLink"], "/api/experiments/" + id + "/results.csv");
  EXPECT_EQ(page["csv"], results_output(harness, {id, "--format", "csv"}, database.path));
  // The PNG's caption, shown under the figure and downloaded beside it as
  // experiment-ID.png.txt: byte for byte the caption file `bikeofc plot` writes beside its
  // figure, with the fixed parameters and the conventions line.
  const std::string figure = harness.file("experiment.png").string();
  const auto plotted = harness.run_cli({"plot", id, "--db", database.path, "--out", figure});
  ASSERT_EQ(plotted.exit_code, 0) << plotted.output;
  std::ifstream sidecar(figure + ".txt");
  std::ostringstream caption;
  caption << sidecar.rdbuf();
  EXPECT_EQ(page["captionFile"], caption.str());
  EXPECT_EQ(page["caption"].get<std::string>() + "\n", caption.str());
  EXPECT_NE(page["captionButton"].get<std::string>().find("experiment-" + id + ".png.txt"),
            std::string::npos)
      << page["captionButton"];
  for (const std::string& fact :
       {std::string("model sdp"), std::string("20 trials per point"), line})
    EXPECT_NE(caption.str().find(fact), std::string::npos) << caption.str() << " lacks " << fact;
}

/// The experiments of a shipped spec file, stored as submitted (queued, no results).
std::vector<std::string> store_spec_file(const std::string& database, const std::string& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  bikeofc::storage::ResultStore store(database);
  std::vector<std::string> names;
  for (const auto& spec : bikeofc::spec::parse_spec_text(text.str())) {
    store.create_experiment(spec, "0.2.0");
    names.push_back(spec.name);
  }
  return names;
}

// The list at first, filtered by two words, sorted by name descending, filtered by state, and
// a row's click: its page, with its figure near the top.
constexpr const char* kListProbe = R"js(
const box = document.getElementById("experiments");
const rows = () => [...box.querySelectorAll("tr.experiment")].map(r => Number(r.dataset.id));
const set = (id, value) => {
  const element = document.getElementById(id);
  if (element.type === "checkbox") element.checked = value; else element.value = value;
  element.dispatchEvent(new Event("input", {bubbles: true}));
};
const first = {rows: rows(), top: box.getBoundingClientRect().top, height: box.getBoundingClientRect().height,
               window: window.innerHeight, rowHeight: box.querySelector("tr.experiment").getBoundingClientRect().height,
               shown: document.getElementById("shown").textContent};
set("filter", "Noise  wheelbase");
const filtered = rows();
const filteredShown = document.getElementById("shown").textContent;
set("filter", "");
set("sort", "name");
set("descending", true);
const byName = rows();
set("descending", false);
set("sort", "id");
set("filter", "queued");
const queued = rows().length;
set("filter", "done");
const done = rows().length;
set("filter", "bdp_trail");
const row = box.querySelector("tr.experiment");
const opened = Number(row.dataset.id);
const updates = Number(document.body.dataset.updates);
row.dispatchEvent(new MouseEvent("click", {bubbles: true}));
while (!(Number(document.body.dataset.updates) > updates)) await new Promise(r => setTimeout(r, 50));
return {first, filtered, filteredShown, byName, queued, done, opened, hash: location.hash,
        listHidden: document.getElementById("list-view").hidden,
        title: document.getElementById("figure-title").textContent,
        figureTop: document.getElementById("figures").getBoundingClientRect().top,
        fixed: document.getElementById("fixed-parameters").textContent};
)js";

TEST(DashboardPage, TheListOf67ExperimentsIsCompactFilteredSortedAndOpensEach) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromiumForThePageTests;
  RunnerHarness harness;
  const std::string database = harness.file("study.db").string();
  const std::vector<std::string> names = store_spec_file(
      database, BIKEOFC_TEST_SOURCE_DIR "/schemas/examples/maris2023/bdp-sensitivity.json");
  ASSERT_EQ(names.size(), 67u);
  DashboardProcess dashboard({"--db", database}, harness.file("dashboard.log").string());
  PageProbe probe(dashboard.port, probe_script(kListProbe));
  const json list = probe.run(harness, "", "list.html", 1400, 1000, 8000);
  ASSERT_FALSE(list.is_null()) << harness.read_log("list.html");
  ASSERT_FALSE(list.contains("probe_error")) << list.dump(2);

  // All 67, in id order, in a box of at most 55% of the window near the top, in rows of one
  // line each.
  std::vector<int> ids(67);
  for (int i = 0; i < 67; ++i) ids[static_cast<std::size_t>(i)] = i + 1;
  EXPECT_EQ(list["first"]["rows"], json(ids));
  EXPECT_LT(list["first"]["top"].get<double>(), 200);
  EXPECT_LE(list["first"]["height"].get<double>(), 0.56 * list["first"]["window"].get<double>());
  EXPECT_LT(list["first"]["rowHeight"].get<double>(), 28);
  EXPECT_EQ(list["first"]["shown"], "67 of 67 shown (67 queued)");
  // Filtered: every word, any case, in the name (or kind, state, message).
  std::vector<int> expected;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].find("noise") != std::string::npos &&
        names[i].find("wheelbase") != std::string::npos)
      expected.push_back(static_cast<int>(i) + 1);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(list["filtered"], json(expected));
  EXPECT_EQ(
      list["filteredShown"].get<std::string>().rfind(std::to_string(expected.size()) + " of 67", 0),
      0u);
  // Sorted by name, descending.
  std::vector<std::pair<std::string, int>> by_name;
  for (std::size_t i = 0; i < names.size(); ++i)
    by_name.push_back({names[i], static_cast<int>(i) + 1});
  std::sort(by_name.begin(), by_name.end(), [](const auto& a, const auto& b) { return a > b; });
  std::vector<int> name_order;
  for (const auto& [name, id] : by_name) name_order.push_back(id);
  EXPECT_EQ(list["byName"], json(name_order));
  // By state.
  EXPECT_EQ(list["queued"], 67);
  EXPECT_EQ(list["done"], 0);
  // A row's click opens its page, whose figure starts near the top.
  const int opened = list["opened"];
  EXPECT_NE(names[static_cast<std::size_t>(opened - 1)].find("bdp_trail"), std::string::npos);
  EXPECT_EQ(list["hash"], "#experiment=" + std::to_string(opened));
  EXPECT_TRUE(list["listHidden"].get<bool>());
  EXPECT_NE(list["title"].get<std::string>().find(names[static_cast<std::size_t>(opened - 1)]),
            std::string::npos);
  EXPECT_LT(list["figureTop"].get<double>(), 400);
  EXPECT_NE(list["fixed"].get<std::string>().find("model bdp"), std::string::npos);
}

// Adaptive experiments as the coordinator reports them once the other half of issue 33 gives
// their rounds ("adaptive" in `status`): a converged threshold experiment and a traced
// boundary, both done with most of their budget unspent.
class AdaptiveProgressSource : public bikeofc::dashboard::DashboardSource {
 public:
  json experiments() override {
    return json::array({experiment(1, "threshold", "trials", 64, 800,
                                   {{"rounds", 2},
                                    {"rounds_limit", 25},
                                    {"thresholds", 2},
                                    {"converged", 2},
                                    {"budget_spent", 0}}),
                        experiment(2, "boundary", "analyses", 2514, 49923,
                                   {{"level", 3}, {"levels", 3}, {"boundaries", 3}, {"traced", 3}}),
                        experiment(3, "trials", "trials", 300, 400, nullptr)});
  }
  json workers() override { return nullptr; }
  json failures() override { return {{"failed_jobs", json::array()}, {"stuck_jobs", nullptr}}; }
  std::optional<json> points(std::int64_t) override { return std::nullopt; }
  std::vector<std::string> kind_views() const override { return {"thresholds", "boundaries"}; }
  std::optional<json> kind_view(const std::string&, std::int64_t) override { return std::nullopt; }
  std::optional<std::string> read_only_reason() const override { return "read-only: a test"; }
  json cancel(std::int64_t) override { throw std::invalid_argument("read-only"); }

 private:
  static json experiment(std::int64_t id, const std::string& kind, const std::string& results,
                         std::int64_t done, std::int64_t total, json adaptive) {
    json e = {{"id", id},
              {"name", kind + "-study"},
              {"status", "done"},
              {"kind", kind},
              {"results", results},
              {"results_done", done},
              {"results_total", total},
              {"results_failed", 0},
              {"rate", nullptr},
              {"eta_seconds", nullptr},
              {"workers", nullptr},
              {"message", ""}};
    if (!adaptive.is_null()) e["adaptive"] = adaptive;
    return e;
  }
};

TEST(DashboardPage, AdaptiveProgressIsRoundsAndConvergenceNotAShareOfTheBudget) {
  if (!have_chromium()) GTEST_SKIP() << kNoChromiumForThePageTests;
  RunnerHarness harness;
  AdaptiveProgressSource source;
  bikeofc::dashboard::DashboardServer server(source, "127.0.0.1", 0);
  std::thread serving([&server] { server.serve(); });
  PageProbe probe(server.port(), probe_script(R"js(
    const cells = {};
    for (const row of document.querySelectorAll("tr.experiment"))
      cells[row.dataset.id] = [...row.querySelectorAll("td")].map(td => td.textContent.trim());
    return cells;)js"));
  const json cells = probe.run(harness, "", "list.html");
  server.stop();
  serving.join();
  ASSERT_FALSE(cells.is_null()) << harness.read_log("list.html");
  ASSERT_FALSE(cells.contains("probe_error")) << cells.dump(2);
  // Columns: id, name, kind, state, work done, done, ...
  EXPECT_EQ(cells["1"][3], "done");
  EXPECT_EQ(cells["1"][4], "round 2 of at most 25: 2/2 converged");
  EXPECT_EQ(cells["1"][5], "budget 800");
  EXPECT_EQ(cells["2"][4], "level 3/3: 3/3 traced");
  EXPECT_EQ(cells["2"][5], "budget 49923");
  for (const char* id : {"1", "2"})
    for (const auto& cell : cells[id])
      EXPECT_EQ(cell.get<std::string>().find('%'), std::string::npos) << cell;
  // A sweep's progress is its share of its results.
  EXPECT_EQ(cells["3"][4], "75.0%");
  EXPECT_EQ(cells["3"][5], "300 / 400 trials");
}

}  // namespace
