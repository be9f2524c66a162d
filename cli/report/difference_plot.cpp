// The differences to a reference point along an axis (difference_plot.hpp).

#include "difference_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "axis_label.hpp"
#include "conventions.hpp"
#include "gnuplot.hpp"
#include "point_comparison.hpp"
#include "table_format.hpp"
#include "usage_error.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::json;

struct Reference {
  std::string axis;
  json value;
};

Reference parse_reference(const std::string& text, const storage::ExperimentRow& experiment) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw UsageError("--reference " + text + ": expected AXIS=VALUE, e.g. speed_fraction=1");
  Reference reference{text.substr(0, equals), json()};
  bool swept = false;
  std::string axes;
  for (const std::string& axis : experiment.axes) {
    swept = swept || axis == reference.axis;
    axes += (axes.empty() ? "" : ", ") + axis;
  }
  if (!swept)
    throw UsageError("--reference " + text + ": " + reference.axis +
                     " is not a swept axis of experiment " + std::to_string(experiment.id) +
                     " (its axes: " + (axes.empty() ? "none" : axes) + ")");
  const std::string value = text.substr(equals + 1);
  // A number or a JSON value as written; otherwise a choice's bare name.
  reference.value = json::parse(value, nullptr, false);
  if (reference.value.is_discarded()) reference.value = value;
  return reference;
}

// Whether a swept value is the reference value: numbers to the 6 significant digits that
// titles and errors print (a logspace value is not the decimal a user types), anything else
// exactly.
bool same_value(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= 1e-6 * std::max(std::abs(x), std::abs(y));
  }
  return a == b;
}

// The point's values on every axis but `skip`, as a key.
std::string key_without(const json& values, const std::string& skip) {
  json rest = values;
  rest.erase(skip);
  return rest.dump();
}

// A swept value for titles and legends: a choice by name, a number to 6 significant digits.
std::string value_text(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (!value.is_number()) return value.dump();
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value.get<double>());
  return text;
}

}  // namespace

void plot_differences(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                      const DifferencePlotRequest& request) {
  const Reference reference = parse_reference(request.reference, experiment);
  const std::vector<ComparedPoint> points = read_compared_points(store, experiment);
  const std::string& x_axis = experiment.axes.front();

  // The reference point of every group of points that agree on all other axes.
  std::map<std::string, const ComparedPoint*> references;
  for (const ComparedPoint& p : points) {
    if (same_value(p.point.values[reference.axis], reference.value))
      references.emplace(key_without(p.point.values, reference.axis), &p);
  }
  if (references.empty()) {
    std::string values;
    std::map<std::string, bool> seen;
    for (const ComparedPoint& p : points) {
      const std::string v = value_text(p.point.values[reference.axis]);
      if (seen.emplace(v, true).second) values += (values.empty() ? "" : ", ") + v;
    }
    throw UsageError("--reference " + request.reference + ": no point has " + reference.axis +
                     " = " + value_text(reference.value) + " (its values: " + values + ")");
  }

  // One series per combination of the axes other than x (and the reference axis, when that is
  // not x; its own value then names the series, as "value - reference").
  struct Row {
    double x;
    PointComparison comparison;
  };
  std::map<std::string, std::vector<Row>> series;
  bool all_paired = true, any_paired = false;
  std::string unpaired_because;
  std::int64_t fewest_pairs = -1;
  for (const ComparedPoint& p : points) {
    const auto ref = references.find(key_without(p.point.values, reference.axis));
    if (ref == references.end() || ref->second == &p) continue;
    if (p.stored() < 2 || ref->second->stored() < 2) continue;  // nothing stored yet
    std::string name;
    for (const std::string& axis : experiment.axes) {
      if (axis == x_axis) continue;
      name += (name.empty() ? "" : ", ") + axis + " = " + value_text(p.point.values[axis]);
      if (axis == reference.axis) name += " - " + value_text(reference.value);
    }
    PointComparison c = compare_points(p, *ref->second, request.confidence);
    all_paired = all_paired && c.paired;
    any_paired = any_paired || c.paired;
    if (!c.paired) unpaired_because = c.unpaired_because;
    if (c.paired && (fewest_pairs < 0 || c.counts.pairs() < fewest_pairs))
      fewest_pairs = c.counts.pairs();
    const json& x = p.point.values[x_axis];
    if (!x.is_number())
      throw UsageError("--reference: the first axis, " + x_axis +
                       ", is not numeric; plot differences against a numeric axis first");
    series[name].push_back({x.get<double>(), std::move(c)});
  }
  if (series.empty())
    throw UsageError("experiment " + std::to_string(experiment.id) +
                     " has no point with stored trials to compare with its reference");

  const std::string data_file = request.out + ".dat";
  // Whether a measure has any difference to draw (none where every trial skids).
  bool lean_defined = false, curvature_defined = false;
  {
    std::ofstream data(data_file);
    // Columns: x, skid difference [percentage points] and its interval, then the difference
    // of the mean RMS lean and of the mean maximum curvature and their intervals.
    for (const auto& [name, rows] : series) {
      data << "# " << (name.empty() ? "all" : name) << "\n";
      for (const Row& row : rows) {
        const PointComparison& c = row.comparison;
        data << gnuplot_number(row.x) << ' ' << gnuplot_number(100 * c.skid_difference()) << ' '
             << gnuplot_number(100 * c.skid_interval.low) << ' '
             << gnuplot_number(100 * c.skid_interval.high);
        for (const char* measure : {"rms_cog_lean", "max_curvature"}) {
          double d = NAN, low = NAN, high = NAN;
          const bool lean = std::string(measure) == "rms_cog_lean";
          for (const MeasureComparison& m : c.measures) {
            if (m.name != measure) continue;
            d = m.difference.difference;
            low = m.difference.interval.low;
            high = m.difference.interval.high;
          }
          (lean ? lean_defined : curvature_defined) |= std::isfinite(d);
          data << ' ' << gnuplot_number(d) << ' ' << gnuplot_number(low) << ' '
               << gnuplot_number(high);
        }
        data << "\n";
      }
      data << "\n\n";
    }
  }

  const std::string pairing =
      all_paired ? "paired by trial (common random numbers, at least " +
                       std::to_string(fewest_pairs) + " pairs)"
      : any_paired ? "some paired, some independent (" + unpaired_because + ")"
                   : "independent samples (" + unpaired_because + "): unpaired intervals";
  const std::string level = std::to_string(static_cast<int>(std::lround(100 * request.confidence)));
  const std::string title = request.title.value_or(
      experiment.name + ": difference to " + reference.axis + " = " + value_text(reference.value));
  const std::string caption =
      figure_caption({experiment.name + ": each point minus the point with " + reference.axis +
                          " = " + value_text(reference.value) + " and the same other values",
                      pairing},
                     conventions_line(experiment), request.figure);
  const FigureFrame frame = with_caption_room(figure_frame(request.out, 9.0, 12.0, request.figure),
                                              request.out, caption, request.figure);
  write_caption_file(request.out, caption);
  std::vector<double> xs;
  for (const auto& [name, rows] : series) {
    for (const Row& row : rows) xs.push_back(row.x);
  }
  const bool log_x = is_log_spaced(json::parse(experiment.spec_json), x_axis, xs);
  const std::string script_file = request.out + ".gp";
  {
    std::ofstream gp(script_file);
    const std::string data = gnuplot_quote(data_file);
    const double bottom = caption_margin(frame, caption, request.figure);
    // Three panels one above the other, each keeping room under its plot for its tick labels
    // and x label, the first also for its legend (placed there at screen coordinates, so that
    // it covers neither data nor labels).
    const std::vector<std::string> title_rows =
        title.empty() ? std::vector<std::string>{} : wrap_text(title, title_width(frame, 1.2));
    const double line = 1.3 * frame.font / 72.0 / frame.size.height;
    const double top = 1.0 - (static_cast<double>(title_rows.size()) * 1.2 + 0.5) * line;
    const double panel_height = (top - bottom) / 3.0;
    const std::size_t per_row = frame.size.width < 5.0 ? 2 : 3;
    const std::size_t legend_rows = series.size() == 1 && series.begin()->first.empty()
                                        ? 0
                                        : (series.size() + per_row - 1) / per_row;
    gp << gnuplot_preamble(frame, request.out) << "set multiplot"
       << (title.empty() ? std::string()
                         : " title " + gnuplot_lines({title}, title_width(frame, 1.2)) +
                               gnuplot_font(frame, 1.2))
       << "\n"
       << "set grid\nset lmargin 10\nset rmargin 3\n"
       << "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n"
       << "set xlabel " << gnuplot_quote(axis_label(x_axis)) << "\n"
       << "set xzeroaxis lt -1 lw 1\n"
       << (log_x ? "set logscale x\n" + log_tics("x", *std::min_element(xs.begin(), xs.end()),
                                                 *std::max_element(xs.begin(), xs.end()))
                 : std::string())
       // One unnamed series needs no legend.
       << (series.size() == 1 && series.begin()->first.empty() ? "unset key\n" : "");
    const struct {
      int column;
      std::string title, ylabel;
    } panels[] = {{2, "A: skid probability, point - reference (" + level + "% Newcombe)",
                   "difference [percentage points]"},
                  {5, "B: mean RMS CoG lean, trials without skid (" + level + "% t interval)",
                   "difference [rad]"},
                  {8, "C: mean max curvature, trials without skid (" + level + "% t interval)",
                   "difference [1/m]"}};
    for (std::size_t p = 0; p < std::size(panels); ++p) {
      const auto& panel = panels[p];
      const double origin = bottom + static_cast<double>(2 - p) * panel_height;
      gp << "set size 1," << panel_height << "\nset origin 0," << origin << "\n"
         << "set bmargin " << 3.4 + 1.15 * static_cast<double>(p == 0 ? legend_rows : 0) << "\n";
      if (p == 0 && legend_rows > 0)
        gp << "set key at screen 0.5, screen " << origin + 0.25 * line
           << " center bottom horizontal maxcols " << per_row << "\n";
      // The caption under the figure, drawn once: with the last panel.
      if (p + 1 == std::size(panels)) gp << caption_lines(frame, caption, request.figure);
      const bool defined =
          panel.column == 2 || (panel.column == 5 ? lean_defined : curvature_defined);
      // A panel with nothing to draw says so (gnuplot refuses to autoscale no points).
      gp << (defined ? "set autoscale y\nunset label 1\n"
                     : "set yrange [-1:1]\nset label 1 'no trials without skid to compare' at "
                       "graph 0.5, graph 0.5 center\n");
      gp << "set title " << gnuplot_quote(panel.title) << "\nset ylabel "
         << gnuplot_quote(panel.ylabel) << "\nplot ";
      std::size_t index = 0;
      for (const auto& [name, rows] : series) {
        gp << (index ? ", " : "") << data << " index " << index << " using 1:" << panel.column
           << ":" << panel.column + 1 << ":" << panel.column + 2 << " with yerrorlines lw 2 "
           << series_style(index) << " title "
           << gnuplot_quote(name.empty() ? "difference" : gnuplot_plain(name));
        ++index;
      }
      gp << "\nunset key\n";  // the series and colours of panel A's legend, for B and C too
    }
    gp << "unset multiplot\n";
  }
  run_gnuplot(script_file, {data_file}, request.figure);
  std::cout << request.out << "\n";
}

}  // namespace bikeofc::cli
