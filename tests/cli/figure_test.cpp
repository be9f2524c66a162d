// Figures: PNG, PDF or SVG by the --out extension, printed sizes (--size in inches, cm,
// pixels or the column and page presets), --font-size, --keep-script, the caption beside the
// figure or under it; legends that name the y axis of each measure; distinct series styles
// past eight series; no bar for an undefined sd; reference lines inside their axis; labelled
// log decades; stability maps that state their colour range and fixed parameters.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "axis_label.hpp"
#include "cli_process.hpp"
#include "file_text.hpp"
#include "gnuplot.hpp"
#include "stored_experiment.hpp"

namespace {

std::string plot(const StoredExperiment& stored, std::int64_t id, const std::string& out,
                 const std::string& options = "") {
  const Output run = run_bikeofc("plot " + std::to_string(id) + " --db " + stored.database() +
                                 " --out " + stored.file(out).string() + " " + options);
  EXPECT_EQ(run.exit_code, 0) << run.text;
  return file_text(stored.file(out));
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

TEST(Figure, TheOutExtensionChoosesPngPdfOrSvg) {
  const StoredExperiment stored;
  EXPECT_EQ(plot(stored, stored.id(), "f.png").substr(1, 3), "PNG");
  EXPECT_EQ(plot(stored, stored.id(), "f.pdf").substr(0, 5), "%PDF-");
  EXPECT_NE(plot(stored, stored.id(), "f.svg").find("<svg"), std::string::npos);
  const Output jpeg = run_bikeofc("plot 1 --db " + stored.database() + " --out f.jpg");
  EXPECT_EQ(jpeg.exit_code, 2) << jpeg.text;
  EXPECT_NE(jpeg.text.find("must end in .png, .pdf or .svg"), std::string::npos) << jpeg.text;
}

TEST(Figure, SizeSetsThePixelsAndBadSizesAreRefused) {
  const StoredExperiment stored;
  const std::string png = plot(stored, stored.id(), "f.png", "--size 1200x700 --font-size 14");
  EXPECT_EQ(big_endian(png, 16), 1200u);  // IHDR width
  EXPECT_EQ(big_endian(png, 20), 700u);   // IHDR height
  const Output bad = run_bikeofc("plot 1 --db " + stored.database() + " --size 12x");
  EXPECT_EQ(bad.exit_code, 2) << bad.text;
  EXPECT_NE(bad.text.find("expected column (3.5 in wide), page (7.2 in), WxHin, WxHcm, or WxH"),
            std::string::npos)
      << bad.text;
}

// Printed sizes: a PNG at 150 pixels per inch, a PDF's page in points (72 per inch); the
// presets set the width and keep the figure's shape.
TEST(Figure, SizesAreInchesCentimetresOrTheColumnAndPagePresets) {
  const StoredExperiment stored;
  const std::string inches = plot(stored, stored.id(), "in.png", "--size 4x3in");
  EXPECT_EQ(big_endian(inches, 16), 600u);
  EXPECT_EQ(big_endian(inches, 20), 450u);
  const std::string cm = plot(stored, stored.id(), "cm.png", "--size 10.16x7.62cm");
  EXPECT_EQ(big_endian(cm, 16), 600u);
  EXPECT_EQ(big_endian(cm, 20), 450u);
  EXPECT_EQ(big_endian(plot(stored, stored.id(), "column.png", "--size column"), 16), 525u);
  EXPECT_EQ(big_endian(plot(stored, stored.id(), "page.png"), 16), 1080u);  // the default
  const std::string pdf = plot(stored, stored.id(), "column.pdf", "--size column --keep-script");
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 252"), std::string::npos) << "3.5 in = 252 pt";
  // The text at column width is 7 pt as printed, and lines and markers follow it.
  const std::string script = file_text(stored.file("column.pdf.gp"));
  EXPECT_NE(script.find("font 'DejaVu Sans,7'"), std::string::npos) << script;
  EXPECT_NE(script.find("linewidth 0.7"), std::string::npos) << script;
}

// The caption (fixed parameters, conventions) is no title block: it is written beside the
// figure, drawn under it only with --caption, and without the conventions with
// --no-conventions; --title '' leaves the figure without a title.
TEST(Figure, TheCaptionIsASidecarOrALineUnderTheFigure) {
  const StoredExperiment stored;
  const std::string plain = plot(stored, stored.id(), "plain.svg", "--title ''");
  EXPECT_EQ(plain.find("conventions:"), std::string::npos);
  EXPECT_EQ(plain.find(StoredExperiment::kName), std::string::npos) << "no title";
  const std::string caption = file_text(stored.file("plain.svg.txt"));
  EXPECT_NE(caption.find("conventions: "), std::string::npos) << caption;
  EXPECT_NE(caption.find("2 trials per point"), std::string::npos) << caption;
  const std::string drawn = plot(stored, stored.id(), "drawn.svg", "--caption");
  EXPECT_NE(drawn.find("conventions: "), std::string::npos);
  plot(stored, stored.id(), "bare.svg", "--caption --no-conventions");
  EXPECT_EQ(file_text(stored.file("bare.svg.txt")).find("conventions:"), std::string::npos);
}

// A point whose steady trials are fewer than two has no sd: its mean is drawn, no bar.
TEST(Figure, AnUndefinedSdDrawsNoBar) {
  const StoredExperiment stored;
  plot(stored, stored.id(), "sd.png", "--keep-script");
  const std::string script = file_text(stored.file("sd.png.gp"));
  EXPECT_NE(script.find("using 1:5 with linespoints"), std::string::npos) << script;
  EXPECT_NE(script.find("using 1:5:6 with yerrorbars"), std::string::npos) << script;
  EXPECT_EQ(script.find("yerrorlines lw 2 dt 2"), std::string::npos) << script;
}

TEST(Figure, ReferenceLinesAndLogAxes) {
  EXPECT_EQ(bikeofc::cli::axis_top(0.12, {0.3969}), 0.5);  // 0.3969 / 0.9 = 0.441
  EXPECT_EQ(bikeofc::cli::axis_top(0.45, {0.3969}), 0.5);
  EXPECT_EQ(bikeofc::cli::axis_top(0.0, {0.2637}), 0.5);
  EXPECT_EQ(bikeofc::cli::axis_top(0.9, {0.2637}), 1.0);
  // Two decades: 1, 2 and 5 times each labelled, not only the two decades.
  EXPECT_EQ(bikeofc::cli::log_tics("x", 0.01, 0.3),
            "set xtics ('0.01' 0.01, '0.02' 0.02, '0.05' 0.05, '0.1' 0.1, '0.2' 0.2)\n"
            "set mxtics 10\n");
  EXPECT_EQ(bikeofc::cli::log_tics("x", 1e-3, 10),
            "set xtics ('0.001' 0.001, '0.01' 0.01, '0.1' 0.1, '1' 1, '10' 10)\nset mxtics 10\n");
}

TEST(Figure, KeepScriptLeavesTheScriptAndDataThatRedrawTheFigure) {
  const StoredExperiment stored;
  plot(stored, stored.id(), "kept.png");
  EXPECT_FALSE(std::filesystem::exists(stored.file("kept.png.gp")));
  EXPECT_FALSE(std::filesystem::exists(stored.file("kept.png.dat")));
  plot(stored, stored.id(), "kept.png", "--keep-script");
  ASSERT_TRUE(std::filesystem::exists(stored.file("kept.png.gp")));
  ASSERT_TRUE(std::filesystem::exists(stored.file("kept.png.dat")));
  std::filesystem::remove(stored.file("kept.png"));
  const std::string command = "cd '" + stored.file("").string() + "' && gnuplot kept.png.gp";
  EXPECT_EQ(std::system(command.c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(stored.file("kept.png")));
}

TEST(Figure, TheLegendSaysWhichYAxisEachMeasureIsReadOn) {
  const StoredExperiment stored;
  const std::string svg = plot(stored, stored.id(), "axes.svg");
  EXPECT_NE(svg.find("RMS CoG lean, left axis"), std::string::npos);
  EXPECT_NE(svg.find("max curvature, right axis"), std::string::npos);
}

TEST(Figure, TwelveSeriesGetTwelveDistinctStyles) {
  const StoredExperiment stored(12);
  plot(stored, stored.id(), "many.png", "--keep-script");
  const std::string script = file_text(stored.file("many.png.gp"));
  std::set<std::string> styles;
  for (std::size_t at = 0; (at = script.find("lc rgb '", at)) != std::string::npos; ++at)
    styles.insert(script.substr(at, script.find(" title", at) - at));
  EXPECT_GE(styles.size(), 12u) << script;
  std::set<std::string> first_144;
  for (std::size_t i = 0; i < 144; ++i) first_144.insert(bikeofc::cli::series_style(i));
  EXPECT_EQ(first_144.size(), 144u);
}

// Zipped axes move together: one series along the first axis, the others named in the x
// label, never one series per value of the second axis.
TEST(Figure, ZippedAxesDrawOneSeriesAlongTheFirst) {
  const StoredExperiment stored;
  bikeofc::storage::ResultStore store(stored.database());
  const auto spec = bikeofc::spec::parse_experiment(nlohmann::json{
      {"name", "effort-zip"},
      {"model", "sdp"},
      {"trials", 1},
      {"combine", "zip"},
      {"sweep", nlohmann::json::array({nlohmann::json{{"effort_steer", {0.1, 1.0, 10.0}}},
                                       nlohmann::json{{"effort_hip", {0.1, 1.0, 10.0}}}})}});
  const std::int64_t id = store.create_experiment(spec, "0.1.0");
  std::vector<bikeofc::storage::StoredTrial> trials;
  for (std::int64_t point = 0; point < 3; ++point) {
    bikeofc::storage::StoredTrial t;
    t.experiment_id = id;
    t.point = point;
    t.seed = static_cast<std::uint64_t>(point + 1);
    t.result.rms_cog_lean = 0.02;
    t.result.max_curvature = 0.1;
    t.result.intervals = 1000;
    t.worker = "worker-a";
    t.core_version = "0.1.0";
    trials.push_back(t);
  }
  store.insert_trials(trials);
  plot(stored, id, "zip.png", "--keep-script");
  const std::string script = file_text(stored.file("zip.png.gp"));
  EXPECT_NE(script.find("(with effort\\_hip, zipped)"), std::string::npos) << script;
  EXPECT_EQ(script.find("effort\\_hip = "), std::string::npos) << script;
  const std::string data = file_text(stored.file("zip.png.dat"));
  EXPECT_EQ(data.rfind("# ", 0), 0u) << data;
  EXPECT_EQ(data.find("\n# "), std::string::npos) << "one data block, not one per effort_hip value";
}

// The map's colours span its data on both sides of 0 (white): nothing saturates.
TEST(Figure, AStabilityMapStatesItsColourRangeAndFixedParametersWithUnits) {
  const StoredExperiment stored;
  plot(stored, stored.stability_id(), "map.svg", "--keep-script");
  const std::string caption = file_text(stored.file("map.svg.txt"));
  EXPECT_NE(caption.find("fixed: model sdp, controller pd_delay, speed 2.0 m/s, subject A, dt "
                         "0.005 s"),
            std::string::npos)
      << caption;
  EXPECT_NE(caption.find("from the data's most stable -0.4 1/s (blue) to its least stable 2.9 1/s "
                         "(red)"),
            std::string::npos)
      << caption;
  const std::string script = file_text(stored.file("map.svg.gp"));
  EXPECT_NE(script.find("set cbrange [-0.4:2.9]"), std::string::npos) << script;
  EXPECT_NE(script.find(" 0 'white', "), std::string::npos) << script;
}

// A parameter without a label of its own is drawn with its registry unit; one with a label
// keeps it, and a parameter without a unit gets no brackets.
// [W] Fig 11 draws several parameter sets' boundaries in one map: --boundary-of contours each
// map's rate at 0. The stored map's rate is -0.4 + 0.3 * point over kb1 (slowest) and kb2, so
// along kb1 = 0 it crosses 0 between kb2 = 5 (-0.1) and 10 (+0.2), at 5 + 5 / 3.
TEST(Figure, BoundaryOfDrawsEachMapsZeroContourNamedInTheLegend) {
  const StoredExperiment stored;
  const std::string id = std::to_string(stored.stability_id());
  plot(stored, stored.stability_id(), "sets.svg", "--keep-script --boundary-of " + id);
  const std::string script = file_text(stored.file("sets.svg.gp"));
  EXPECT_NE(script.find("set cntrparam levels discrete 0"), std::string::npos) << script;
  EXPECT_NE(script.find("boundary: kb-plane"), std::string::npos) << script;
  std::istringstream lines(file_text(stored.file("sets.svg.boundary1.lines")));
  bool crossing_found = false;
  for (std::string line; std::getline(lines, line);) {
    double kb1 = NAN, kb2 = NAN;
    if (line.empty() || line[0] == '#' || !(std::istringstream(line) >> kb1 >> kb2)) continue;
    if (kb1 == 0.0 && std::abs(kb2 - (5.0 + 5.0 / 3.0)) < 1e-4) crossing_found = true;
  }
  EXPECT_TRUE(crossing_found);

  const Output trials = run_bikeofc("plot " + id + " --db " + stored.database() + " --out " +
                                    stored.file("bad.png").string() + " --boundary-of " +
                                    std::to_string(stored.id()));
  EXPECT_EQ(trials.exit_code, 2) << trials.text;
  EXPECT_NE(trials.text.find("--boundary-of " + std::to_string(stored.id()) + ": experiment"),
            std::string::npos)
      << trials.text;
}

TEST(AxisLabel, AParameterWithoutItsOwnLabelShowsItsRegistryUnit) {
  EXPECT_EQ(bikeofc::cli::axis_label("bikebot_trail"), "bikebot\\_trail [m]");
  EXPECT_EQ(bikeofc::cli::axis_label("bikebot_upper_inertia"),
            "bikebot\\_upper\\_inertia [kg m\\^2]");
  EXPECT_EQ(bikeofc::cli::axis_label("kb2"), "k_{b2} [m^2/s]");
  EXPECT_EQ(bikeofc::cli::axis_label("no_such_axis"), "no\\_such\\_axis");
}

}  // namespace
