// Figures: PNG, PDF or SVG by the --out extension, --size, --font-size, --keep-script;
// legends that name the y axis of each measure; distinct series styles past eight series;
// stability maps that state their colour range and fixed parameters.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "axis_label.hpp"
#include "cli_process.hpp"
#include "gnuplot.hpp"
#include "stored_experiment.hpp"

namespace {

std::string file_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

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
  EXPECT_NE(bad.text.find("expected WxH"), std::string::npos) << bad.text;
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

TEST(Figure, AStabilityMapStatesItsColourRangeAndFixedParameters) {
  const StoredExperiment stored;
  const std::string svg = plot(stored, stored.stability_id(), "map.svg");
  EXPECT_NE(svg.find("fixed: model sdp, controller pd_delay, speed 2.0, subject A, dt 0.005 s"),
            std::string::npos);
  EXPECT_NE(svg.find("colour: spectral abscissa [1/s] from -0.4 (blue) to 0.4 (red)"),
            std::string::npos);
  EXPECT_NE(svg.find("the data's largest is 2.9"), std::string::npos);
  EXPECT_NE(svg.find("beyond saturates"), std::string::npos);
}

// A parameter without a label of its own is drawn with its registry unit; one with a label
// keeps it, and a parameter without a unit gets no brackets.
TEST(AxisLabel, AParameterWithoutItsOwnLabelShowsItsRegistryUnit) {
  EXPECT_EQ(bikeofc::cli::axis_label("bikebot_trail"), "bikebot\\_trail [m]");
  EXPECT_EQ(bikeofc::cli::axis_label("bikebot_upper_inertia"),
            "bikebot\\_upper\\_inertia [kg m\\^2]");
  EXPECT_EQ(bikeofc::cli::axis_label("kb2"), "k_{b2} [m^2/s]");
  EXPECT_EQ(bikeofc::cli::axis_label("no_such_axis"), "no\\_such\\_axis");
}

}  // namespace
