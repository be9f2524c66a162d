// The layout of every kind of figure, read from its SVG (gnuplot's svg terminal writes each
// text at its position, with its font size and anchor): no two texts cover each other
// (boxes estimated from the font size and the string's length: DejaVu Sans averages under
// 0.6 em a character), and every reference line (a horizontal line drawn across a plot: the
// realism bounds, the skid threshold, a target) lies inside its plot, clear of the frame. At
// page width, at column width and at 6 x 8 in, with the caption drawn.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "file_text.hpp"
#include "stored_experiment.hpp"
#include "stored_thresholds.hpp"

namespace {

struct TextBox {
  std::string text;
  double x0, y0, x1, y1;
};

std::string unescaped(std::string text) {
  for (const auto& [entity, character] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}, {"&quot;", "\""}, {"&apos;", "'"}}) {
    for (std::size_t at; (at = text.find(entity)) != std::string::npos;)
      text.replace(at, entity.size(), character);
  }
  return text;
}

// Every text of the SVG as a box: its anchor point, rotation, size and the number of its
// characters (an estimate: 0.58 em per character, 0.78 em above the baseline and 0.22 below).
std::vector<TextBox> text_boxes(const std::string& svg) {
  static const std::regex text_group(
      R"re(<g transform="translate\(([-0-9.]+),([-0-9.]+)\)(?: rotate\(([-0-9.]+)\))?" stroke="none" fill="[^"]*" font-family="[^"]*" font-size="([0-9.]+)"\s+text-anchor="(\w+)">\s*<text>(.*?)</text>)re");
  static const std::regex tag("<[^>]*>");
  std::vector<TextBox> boxes;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text_group);
       it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    const std::string text = unescaped(std::regex_replace(m[6].str(), tag, ""));
    if (text.find_first_not_of(' ') == std::string::npos) continue;
    std::size_t characters = 0;  // UTF-8: count the first bytes of characters only
    for (unsigned char c : text) characters += (c & 0xC0) != 0x80;
    const double x = std::stod(m[1]), y = std::stod(m[2]);
    const double size = std::stod(m[4]);
    const double rotation = m[3].matched ? std::stod(m[3]) : 0.0;
    const double length = 0.58 * size * static_cast<double>(characters);
    const double start = m[5] == "middle" ? -length / 2 : m[5] == "end" ? -length : 0.0;
    const double above = 0.78 * size, below = 0.22 * size;
    TextBox box{text, 0, 0, 0, 0};
    if (std::abs(rotation) < 1) {
      box = {text, x + start, y - above, x + start + length, y + below};
    } else if (std::abs(rotation - 270) < 1 || std::abs(rotation + 90) < 1) {
      // Reading upwards: along -y from the anchor, the glyphs' tops towards -x.
      box = {text, x - above, y - start - length, x + below, y - start};
    } else {
      box = {text, x - below, y + start, x + above, y + start + length};
    }
    boxes.push_back(box);
  }
  return boxes;
}

// The pairs of texts that cover each other (by more than half a pixel each way).
std::vector<std::string> overlapping_texts(const std::vector<TextBox>& boxes) {
  std::vector<std::string> found;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const TextBox &a = boxes[i], &b = boxes[j];
      const double dx = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
      const double dy = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
      if (dx > 0.5 && dy > 0.5) found.push_back("'" + a.text + "' and '" + b.text + "'");
    }
  }
  return found;
}

struct Frame {
  double x0, y0, x1, y1;
};

// The plots' frames: gnuplot's border, a closed rectangle "M x0,y0 L x0,y1 L x1,y1 L x1,y0 L
// x0,y0 Z".
std::vector<Frame> plot_frames(const std::string& svg) {
  static const std::regex border(
      R"re(d='M([0-9.]+),([0-9.]+) L([0-9.]+),([0-9.]+) L([0-9.]+),([0-9.]+) L([0-9.]+),([0-9.]+) L([0-9.]+),([0-9.]+) Z)re");
  std::vector<Frame> frames;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), border); it != std::sregex_iterator();
       ++it) {
    const std::smatch& m = *it;
    std::vector<double> xs, ys;
    for (int k = 1; k <= 10; k += 2) {
      xs.push_back(std::stod(m[k]));
      ys.push_back(std::stod(m[k + 1]));
    }
    frames.push_back(
        {*std::min_element(xs.begin(), xs.end()), *std::min_element(ys.begin(), ys.end()),
         *std::max_element(xs.begin(), xs.end()), *std::max_element(ys.begin(), ys.end())});
  }
  return frames;
}

struct ReferenceLine {
  std::string title;
  double x0, x1, y;
};

// The horizontal lines of the plots: a series whose path, past its legend sample (the
// first "M x,y L x',y" of a titled series), keeps one y over three points or more.
std::vector<ReferenceLine> reference_lines(const std::string& svg) {
  static const std::regex plot_group(R"re(<g id="gnuplot_plot_\w+" ><title>(.*?)</title>)re");
  static const std::regex path(R"re(<path [^>]*?d='([^']*)')re");
  static const std::regex point(R"re([ML]([-0-9.]+),([-0-9.]+))re");
  std::vector<ReferenceLine> lines;
  std::vector<std::pair<std::size_t, std::string>> groups;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), plot_group);
       it != std::sregex_iterator(); ++it)
    groups.emplace_back(static_cast<std::size_t>(it->position()), (*it)[1].str());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::size_t end = g + 1 < groups.size() ? groups[g + 1].first : svg.size();
    const std::string body = svg.substr(groups[g].first, end - groups[g].first);
    std::smatch p;
    if (!std::regex_search(body, p, path)) continue;
    const std::string d = p[1].str();
    std::vector<std::pair<double, double>> points;
    for (auto it = std::sregex_iterator(d.begin(), d.end(), point); it != std::sregex_iterator();
         ++it)
      points.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    // The legend's sample: two points, then a new move.
    const std::size_t second_move = d.find('M', 1);
    if (!groups[g].second.empty() && second_move != std::string::npos && points.size() > 2)
      points.erase(points.begin(), points.begin() + 2);
    if (points.size() < 3) continue;
    const bool flat = std::all_of(points.begin(), points.end(), [&](const auto& q) {
      return std::abs(q.second - points.front().second) < 0.01;
    });
    if (!flat) continue;
    lines.push_back({unescaped(groups[g].second), points.front().first, points.back().first,
                     points.front().second});
  }
  return lines;
}

// Each reference line inside the frame it is drawn in, at least 3% of its height from the top
// and the bottom.
std::vector<std::string> lines_outside(const std::string& svg) {
  const std::vector<Frame> frames = plot_frames(svg);
  std::vector<std::string> found;
  for (const ReferenceLine& line : reference_lines(svg)) {
    const auto frame = std::find_if(frames.begin(), frames.end(), [&](const Frame& f) {
      return line.x0 >= f.x0 - 1 && line.x1 <= f.x1 + 1 && line.y >= f.y0 - 1 && line.y <= f.y1 + 1;
    });
    if (frame == frames.end()) {
      found.push_back("'" + line.title + "' is in no plot");
      continue;
    }
    const double clear = 0.03 * (frame->y1 - frame->y0);
    if (line.y < frame->y0 + clear || line.y > frame->y1 - clear)
      found.push_back("'" + line.title + "' lies on the frame (y " + std::to_string(line.y) +
                      ", frame " + std::to_string(frame->y0) + " to " + std::to_string(frame->y1) +
                      ")");
  }
  return found;
}

// Draws with `command` (which ends in --out) into NAME.svg at each size, with the caption,
// and checks the layout; `reference_lines_expected` of them are found at page width.
void check_figure(const std::filesystem::path& directory, const std::string& name,
                  const std::string& command, std::size_t reference_lines_expected) {
  for (const std::string& size : std::vector<std::string>{"page", "column", "6x8in"}) {
    const std::filesystem::path svg = directory / (name + "-" + size + ".svg");
    const Output run = run_bikeofc(command + " '" + svg.string() + "' --caption --size " + size);
    ASSERT_EQ(run.exit_code, 0) << name << " " << size << ": " << run.text;
    const std::string text = file_text(svg);
    const std::vector<TextBox> boxes = text_boxes(text);
    EXPECT_GE(boxes.size(), 5u) << name << " " << size << ": the texts were not found";
    for (const std::string& pair : overlapping_texts(boxes))
      ADD_FAILURE() << name << " at " << size << ": texts overlap: " << pair;
    for (const std::string& line : lines_outside(text))
      ADD_FAILURE() << name << " at " << size << ": reference line " << line;
    if (size == "page") {
      EXPECT_GE(reference_lines(text).size(), reference_lines_expected) << name;
    }
    EXPECT_TRUE(std::filesystem::exists(svg.string() + ".txt")) << name << ": no caption file";
  }
}

TEST(FigureLayout, TrialFiguresLeaveEveryTextClearAndTheirBoundsInside) {
  const StoredExperiment stored;
  const std::string db = " --db " + stored.database();
  check_figure(stored.file(""), "trials", "plot " + std::to_string(stored.id()) + db + " --out", 2);
  check_figure(stored.file(""), "difference",
               "plot " + std::to_string(stored.id()) + db + " --reference speed_fraction=0.9 --out",
               0);
}

TEST(FigureLayout, StabilityMapsLeaveEveryTextClear) {
  const StoredExperiment stored;
  check_figure(
      stored.file(""), "map",
      "plot " + std::to_string(stored.stability_id()) + " --db " + stored.database() + " --out", 0);
}

TEST(FigureLayout, ThresholdFiguresLeaveEveryTextClearAndTheirTargetInside) {
  const StoredThresholds stored;
  check_figure(stored.file(""), "thresholds",
               stored.command("plot " + std::to_string(stored.id())) + " --out", 1);
}

TEST(FigureLayout, BoundaryAndEigenvalueFiguresLeaveEveryTextClear) {
  const StoredExperiment stored;  // for its directory
  check_figure(stored.file(""), "boundary",
               "boundary --model sdp --controller pd_delay --subject A --speed 2 --dt 0.005 "
               "--x kb1=0:30 --y kb2=0:10 --coarse 9 --levels 1 --out",
               0);
  check_figure(stored.file(""), "eigen",
               "eigen --model bdp --bicycle meijaard2007 --no-upper-body --plot", 0);
}

// plot-trace's four panels, each with its legend beside it and as many tick labels as its
// height holds, and the caption under the last; its skid threshold lies inside the curvature
// axis (its range is the data's and the threshold's).
TEST(FigureLayout, TraceFiguresLeaveEveryTextClear) {
  const StoredExperiment stored;  // for its directory
  const std::string trace = stored.file("trace.csv").string();
  const Output traced = run_bikeofc("trial --model sdp --duration 5 --trace '" + trace + "'");
  ASSERT_EQ(traced.exit_code, 0) << traced.text;
  check_figure(stored.file(""), "trace", "plot-trace '" + trace + "' --out", 2);
}

}  // namespace
