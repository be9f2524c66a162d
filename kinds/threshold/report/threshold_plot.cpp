#include "threshold/report/threshold_plot.hpp"

#include <fstream>
#include <map>

#include "axis_label.hpp"
#include "conventions.hpp"
#include "table_format.hpp"
#include "threshold/report/threshold_figure.hpp"

namespace bikeofc::cli {
namespace {

/// "speed_fraction = 1.05, ..." for a panel's title; "" without other axes.
std::string grid_point_label(const nlohmann::json& values) {
  std::string label;
  for (const auto& [axis, value] : values.items())
    label += (label.empty() ? "" : ", ") + axis + " = " + format_value(value);
  return label;
}

}  // namespace

std::string threshold_caption(const storage::ExperimentRow& experiment,
                              const FigureOptions& figure) {
  const auto& computation = std::get<spec::ThresholdComputation>(experiment.computation);
  return figure_caption(
      {experiment.name,
       "per level, the share of trials with skid and its Wilson 95% interval; the fitted "
       "psychometric curve; the threshold with its " +
           format_number(100.0 * computation.credibility, "%.4g") + "% credible interval"},
      conventions_line(experiment), figure);
}

void plot_thresholds(const storage::ExperimentRow& experiment,
                     const std::vector<storage::StoredThreshold>& thresholds,
                     const std::vector<storage::PointSummary>& points, const std::string& out,
                     const std::string& title, const FigureOptions& figure) {
  const auto& computation = std::get<spec::ThresholdComputation>(experiment.computation);
  std::map<std::int64_t, std::vector<const storage::StoredThreshold*>> panels;
  for (const auto& row : thresholds) panels[row.grid_point].push_back(&row);
  if (panels.empty())
    throw std::runtime_error("experiment " + std::to_string(experiment.id) +
                             " has no thresholds stored yet");
  // Two panels a row at page width; one at column width, where two would not fit their text.
  const bool narrow = figure_frame(out, 9.0, 9.0, figure).size.width < 5.0;
  const std::size_t columns = panels.size() == 1 || narrow ? 1 : 2;
  const std::size_t rows = (panels.size() + columns - 1) / columns;
  const double width = columns == 1 ? 9.0 : 14.0;
  const double height = 1.2 + 5.2 * static_cast<double>(rows);
  FigureFrame frame = figure_frame(out, width, height, figure);
  const std::string caption = threshold_caption(experiment, figure);
  write_caption_file(out, caption);
  frame = with_caption_room(frame, out, caption, figure);

  // Per panel three data blocks: the levels' skid fractions, the fitted curves (one run per
  // edge), the thresholds with their intervals.
  const std::string data_file = out + ".dat";
  {
    std::ofstream data(data_file);
    for (const auto& [grid_point, members] : panels) {
      data << "# grid point " << grid_point << ": trials by level\n";
      for (const ThresholdLevel& level : threshold_levels(computation, grid_point, points)) {
        const storage::PointSummary& p = level.summary;
        data << gnuplot_number(level.stimulus) << ' ' << gnuplot_number(p.skid_pct / 100.0) << ' '
             << gnuplot_number(p.skid_ci_low / 100.0) << ' '
             << gnuplot_number(p.skid_ci_high / 100.0) << ' ' << p.trials << "\n";
      }
      data << "\n\n# fitted curves\n";
      for (const auto* row : members) {
        const std::vector<CurveSample> curve = fitted_curve(computation, *row);
        if (curve.empty()) continue;
        for (const CurveSample& sample : curve)
          data << gnuplot_number(sample.stimulus) << ' ' << gnuplot_number(sample.skid_probability)
               << "\n";
        data << "\n";  // a break in the line between two edges
      }
      data << "\n# thresholds\n";
      for (const auto* row : members) {
        data << gnuplot_number(row->estimate) << ' ' << gnuplot_number(computation.shape.target)
             << ' ' << gnuplot_number(row->interval_low) << ' '
             << gnuplot_number(row->interval_high) << "\n";
      }
      data << "\n\n";
    }
  }

  const std::string script_file = out + ".gp";
  {
    std::ofstream gp(script_file);
    const std::string data = gnuplot_quote(data_file);
    const std::string interval = format_number(100.0 * computation.credibility, "%.4g");
    const double bottom = caption_margin(frame, caption, figure);
    gp << gnuplot_preamble(frame, out) << "set multiplot layout " << rows << "," << columns
       << (title.empty() ? std::string()
                         : " title " + gnuplot_lines({title}, title_width(frame, 1.2)) +
                               gnuplot_font(frame, 1.2))
       // Margins that keep room for the legend under the panels (and the caption).
       << (" margins screen " + std::to_string(8.0 * frame.font / 72.0 / frame.size.width) +
           ", screen 0.97, screen " +
           std::to_string(bottom + 7.0 * 1.3 * frame.font / 72.0 / frame.size.height) +
           ", screen " + std::to_string(1.0 - 6.0 * 1.3 * frame.font / 72.0 / frame.size.height) +
           " spacing screen 0.06, screen " +
           std::to_string(9.0 * 1.3 * frame.font / 72.0 / frame.size.height))
       << "\n"
       // One legend, under the last panel (the panels share their styles).
       << "set grid\nunset key\nset yrange [-0.03:1.03]\n"
       << "set xrange [" << gnuplot_number(computation.axis.low) << ":"
       << gnuplot_number(computation.axis.high) << "]\n"
       << (computation.axis.scale == analysis::AxisScale::log
               ? "set logscale x\n" + log_tics("x", computation.axis.low, computation.axis.high)
               : std::string())
       << "set xlabel " << gnuplot_quote(axis_label(computation.stimulus)) << "\n"
       << "set ylabel 'P(skid)'\n";
    std::size_t block = 0;
    for (const auto& [grid_point, members] : panels) {
      const std::string where = grid_point_label(members.front()->values);
      std::string summary;
      for (const auto* row : members) {
        summary += (summary.empty() ? "" : "; ") +
                   (row->edge == spec::ThresholdEdgeName::kSingle ? "" : row->edge + " ") +
                   format_number(row->estimate, "%.4g") + " [" +
                   format_number(row->interval_low, "%.4g") + ", " +
                   format_number(row->interval_high, "%.4g") + "], " + std::to_string(row->trials) +
                   " trials";
      }
      if (block / 3 + 1 == panels.size())
        gp << caption_lines(frame, caption, figure) << "set key at screen 0.5, screen "
           << bottom + 0.3 * 1.3 * frame.font / 72.0 / frame.size.height
           << " center bottom horizontal maxcols 2\n";
      gp << "set title "
         << gnuplot_lines({where.empty() ? summary : where, where.empty() ? "" : summary},
                          title_width(frame, 1.0, 1.0 / static_cast<double>(columns)))
         << gnuplot_font(frame, 1.0) << "\n"
         << "plot " << data << " index " << block
         << " using 1:2:3:4 with yerrorbars pt 7 ps 1.0*S lc rgb '#1f77b4' title 'trials with skid "
            "per level (Wilson 95%)', "
         << data << " index " << block + 1
         << " using 1:2 with lines lw 2 lc rgb '#d62728' title 'fitted curve', " << data
         << " index " << block + 2
         << " using 1:2:3:4 with xerrorbars pt 9 ps 1.6*S lw 2 lc rgb 'black' title "
         << gnuplot_quote("threshold, " + interval + "% credible interval") << ", "
         << gnuplot_number(computation.shape.target)
         << " with lines dt 2 lc rgb 'grey40' title 'target'\n";
      block += 3;
    }
    gp << "unset multiplot\n";
  }
  run_gnuplot(script_file, {data_file}, figure);
}

}  // namespace bikeofc::cli
