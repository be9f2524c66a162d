// `bikeofc plot-trace FILE.csv --out FILE.png|.pdf|.svg [figure options]`: the time series of
// one trial, four panels; the skid threshold drawn inside the curvature panel's range.
// The panels are placed at screen coordinates, each legend to the right of its panel and the
// caption under the last one, and every axis gets as many tick labels as its length holds
// (the ranges are read from the trace), so that no two texts meet at any size.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "gnuplot.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

struct PlotTraceOptions {
  std::string trace_file;
  std::string out;
  std::optional<std::string> title;  // "" for none
  double max_curvature = 0.3969;
  FigureOptions figure;
};

struct TraceSeries {
  const char* column;
  const char* style;  // gnuplot's `with ...` and line options
  const char* title;  // in gnuplot's enhanced text
};

struct TracePanel {
  const char* y_label;
  std::vector<TraceSeries> series;
};

/// The four panels, top to bottom; the last is the curvature, with the skid threshold.
const std::vector<TracePanel>& trace_panels() {
  static const std::vector<TracePanel> panels{
      {"lean angle [rad]",
       {{"phi1", "lines lw 1.5", "lower body {/Symbol f}_1"},
        {"phi2", "lines lw 1.5", "upper body {/Symbol f}_2"},
        {"cog_lean", "lines lw 2", "combined CoG {/Symbol q}_c"},
        {"phi1_hat", "lines dt 2", "estimate of {/Symbol f}_1"}}},
      {"steering",
       {{"delta", "lines lw 1.5", "angle {/Symbol d} [rad]"},
        {"delta_rate", "lines lw 1", "rate d{/Symbol d}/dt [rad/s]"},
        {"delta_hat", "lines dt 2", "estimate of {/Symbol d} [rad]"}}},
      {"torque [N m]",
       {{"steer_torque", "lines", "steering T_{/Symbol d}"},
        {"hip_torque", "lines", "hip T_{/Symbol f}"}}},
      {"curvature [1/m]", {{"curvature", "lines lw 1.5", "path curvature {/Symbol k}"}}}};
  return panels;
}

/// The characters a legend entry shows (enhanced text's markup and font names left out).
std::size_t shown_length(const std::string& title) {
  std::size_t length = 0;
  for (std::size_t i = 0; i < title.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(title[i]);
    if (c == '{' && i + 1 < title.size() && title[i + 1] == '/') {
      i = title.find(' ', i);  // "{/Symbol f}": the font name is not shown
      if (i == std::string::npos) break;
      continue;
    }
    if (c == '{' || c == '}' || c == '_' || c == '^') continue;
    length += (c & 0xC0) != 0x80;
  }
  return length;
}

struct ValueRange {
  double low = INFINITY, high = -INFINITY;
  void add(double value) {
    if (!std::isfinite(value)) return;
    low = std::min(low, value);
    high = std::max(high, value);
  }
};

/// Each column's range over its finite values, read from the trace CSV (its first line names
/// the columns).
std::map<std::string, ValueRange> column_ranges(const std::string& trace_file) {
  std::ifstream in(trace_file);
  std::string line;
  if (!std::getline(in, line)) throw UsageError("TRACE " + trace_file + ": empty file");
  std::vector<std::string> names;
  {
    std::istringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  }
  std::map<std::string, ValueRange> ranges;
  std::vector<ValueRange*> by_column;
  for (const std::string& name : names) by_column.push_back(&ranges[name]);
  while (std::getline(in, line)) {
    const char* at = line.c_str();
    for (std::size_t k = 0; k < by_column.size() && *at; ++k) {
      char* end = nullptr;
      const double value = std::strtod(at, &end);
      if (end != at) by_column[k]->add(value);
      at = end;
      while (*at && *at != ',') ++at;
      if (*at == ',') ++at;
    }
  }
  return ranges;
}

struct AxisTics {
  double low, high, step;
};

/// An axis over `range` with room for a line at either end (4% of the span) and at most `steps`
/// steps between its tick labels (at multiples of the step).
AxisTics data_axis(ValueRange range, int steps) {
  if (!(range.high >= range.low)) range = {-1.0, 1.0};
  if (!(range.high > range.low)) {
    const double pad = range.low == 0.0 ? 1.0 : 0.1 * std::abs(range.low);
    range = {range.low - pad, range.high + pad};
  }
  const double pad = 0.04 * (range.high - range.low);
  return {range.low - pad, range.high + pad, tic_step(range.high - range.low + 2 * pad, steps)};
}

void run(const PlotTraceOptions& options) {
  if (!std::filesystem::exists(options.trace_file)) {
    throw UsageError("TRACE " + options.trace_file + ": no such file");
  }
  const std::string out =
      options.out.empty()
          ? std::filesystem::path(options.trace_file).replace_extension(".png").string()
          : options.out;
  FigureFrame frame = figure_frame(out, 10.0, 11.0, options.figure);
  const std::string script_file = out + ".gp";
  const std::string data = gnuplot_quote(options.trace_file);
  const std::string title = options.title.value_or("Closed-loop trial");
  const std::string caption = figure_caption(
      {"the time series of one closed-loop trial (" + options.trace_file + ")",
       "skid threshold |curvature| = " + format_number(options.max_curvature, "%.4g") + " 1/m"},
      "", options.figure);
  write_caption_file(out, caption);
  frame = with_caption_room(frame, out, caption, options.figure);
  const std::map<std::string, ValueRange> ranges = column_ranges(options.trace_file);
  const auto range_of = [&](const char* column) {
    const auto found = ranges.find(column);
    return found == ranges.end() ? ValueRange{} : found->second;
  };
  const std::vector<TracePanel>& panels = trace_panels();

  // The layout in inches of text: a line of base text, the width of a character.
  const double line_in = 1.3 * frame.font / 72.0, char_in = 0.6 * frame.font / 72.0;
  const double height = frame.size.height, width = frame.size.width;
  // Left: the y label and tick labels of up to six characters ("-0.15"); right: the
  // legends, as wide as their longest entry and its sample.
  std::size_t longest = 0;
  for (const TracePanel& panel : panels)
    for (const TraceSeries& series : panel.series)
      longest = std::max(longest, shown_length(series.title));
  longest = std::max(longest, std::string("skid threshold").size());
  const double left = (6.0 * 0.6 + 3.0) * frame.font / 72.0 / width;
  const double right = 1.0 - ((static_cast<double>(longest) + 5.0) * char_in + 0.1) / width;
  // Bottom: the caption, the last panel's tick labels and the x label; between panels: the
  // upper one's tick labels; top: the title.
  const double bottom = caption_margin(frame, caption, options.figure) + 2.7 * line_in / height;
  const double top = 1.0 - (title.empty() ? 0.6 : 2.2) * line_in / height;
  const double gap = 2.0 * line_in / height;
  const double panel_height = (top - bottom - gap * static_cast<double>(panels.size() - 1)) /
                              static_cast<double>(panels.size());
  // Tick labels at least two lines of text apart; along time, a label's width and two
  // characters apart.
  const int y_steps =
      std::max(2, static_cast<int>(panel_height * height / (2.0 * frame.font / 72.0)));
  const ValueRange time = range_of("t");
  AxisTics x_axis = data_axis(time, 10);
  for (int pass = 0; pass < 2; ++pass) {  // the steps that fit the labels of the last guess
    std::size_t label = 1;
    const double low = std::isfinite(time.low) ? time.low : x_axis.low;
    const double high = std::isfinite(time.high) ? time.high : x_axis.high;
    for (double t = std::ceil(low / x_axis.step - 1e-9) * x_axis.step;
         t <= high + 1e-9 * x_axis.step; t += x_axis.step) {
      char text[32];
      std::snprintf(text, sizeof text, "%g", std::abs(t) < 1e-9 * x_axis.step ? 0.0 : t);
      label = std::max(label, std::string(text).size());
    }
    const int x_steps = std::max(
        2,
        static_cast<int>((right - left) * width / ((static_cast<double>(label) + 2.0) * char_in)));
    x_axis = data_axis(time, x_steps);
  }

  {
    std::ofstream script(script_file);
    script << gnuplot_preamble(frame, out) << "set datafile separator ','\n"
           << "set grid\nset multiplot"
           << (title.empty()
                   ? std::string()
                   : " title " + gnuplot_quote(gnuplot_plain(title)) + gnuplot_font(frame, 1.2))
           << "\n"
           << "set lmargin at screen " << left << "\nset rmargin at screen " << right << "\n"
           << "set xrange [" << gnuplot_number(std::isfinite(time.low) ? time.low : 0.0) << ":"
           << gnuplot_number(std::isfinite(time.high) ? time.high : 1.0) << "]\n"
           << "set xtics " << gnuplot_number(x_axis.step)
           << "\n"
           // Each legend to the right of its panel, from its top: sample, then text.
           << "set key reverse Left samplen 2\n";
    for (std::size_t p = 0; p < panels.size(); ++p) {
      const TracePanel& panel = panels[p];
      const bool last = p + 1 == panels.size();
      const double panel_top = top - static_cast<double>(p) * (panel_height + gap);
      ValueRange values;
      for (const TraceSeries& series : panel.series) {
        const ValueRange r = range_of(series.column);
        values.add(r.low);
        values.add(r.high);
      }
      AxisTics y_axis{};
      if (last) {
        // The curvature's range: the data's and the skid threshold's, the threshold well
        // inside it (never on the frame).
        const double reach =
            1.12 * std::max({std::abs(values.low), std::abs(values.high), options.max_curvature});
        const double m = std::isfinite(reach) ? reach : 1.12 * options.max_curvature;
        y_axis = {-m, m, tic_step(2.0 * m, y_steps)};
      } else {
        y_axis = data_axis(values, y_steps);
      }
      script << "set tmargin at screen " << panel_top << "\nset bmargin at screen "
             << panel_top - panel_height << "\n"
             << "set key at screen " << right + 0.1 / width << ", screen " << panel_top
             << " left top\n"
             << "set ylabel " << gnuplot_quote(panel.y_label) << "\n"
             << "set yrange [" << gnuplot_number(y_axis.low) << ":" << gnuplot_number(y_axis.high)
             << "]\nset ytics " << gnuplot_number(y_axis.step) << "\n";
      if (last) {
        script << caption_lines(frame, caption, options.figure)  // once, with the last panel
               << "set xlabel 'time [s]'\n";
      }
      script << "plot ";
      for (std::size_t s = 0; s < panel.series.size(); ++s) {
        const TraceSeries& series = panel.series[s];
        script << (s ? ", " : "") << (s ? "''" : data) << " using 't':'" << series.column
               << "' with " << series.style << " title " << gnuplot_quote(series.title);
      }
      if (last) {
        script << ", " << options.max_curvature
               << " with lines dt 3 lc 'red' title 'skid threshold', " << -options.max_curvature
               << " with lines dt 3 lc 'red' notitle";
      }
      script << "\n";
    }
    script << "unset multiplot\n";
  }
  run_gnuplot(script_file, {}, options.figure);  // the data is the user's trace file
  std::cout << out << "\n";
}

}  // namespace

void register_plot_trace_command(CLI::App& app) {
  auto* command =
      app.add_subcommand("plot-trace", "Plot the time series written by `bikeofc trial --trace`");
  auto options = std::make_shared<PlotTraceOptions>();
  command->add_option("TRACE", options->trace_file, "CSV file from `bikeofc trial --trace`")
      ->required();
  command->add_option("--out", options->out,
                      "Output figure (.png, .pdf or .svg); default: TRACE with .png");
  command->add_option("--title", options->title, "Figure title ('' for none)");
  command->add_option("--max-curvature", options->max_curvature, "Skid threshold to draw [1/m]")
      ->capture_default_str();
  add_figure_options(*command, options->figure);
  command->callback([options] { run(*options); });
}

}  // namespace bikeofc::cli
