// `bikeofc plot ID` of a trials experiment: the paper-style figure ([M] Figs 6 to 9). Panel
// A: % of trials with skid against the swept parameter, with its Wilson 95% interval. Panel B:
// over the trials without skid, the mean RMS combined-CoG lean angle and the mean maximum
// curvature with their standard deviations, and [M]'s realism bounds; where the model has
// [W]'s balance metric (the bikebot), panel B is BM's mean and sd over every trial instead
// (their riders skid in every trial, so no trial is without skid), with [W] Fig 10(a)'s
// values when the x axis is the added steering actuation delay.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "axis_label.hpp"
#include "gnuplot.hpp"
#include "table_format.hpp"
#include "trials/report/trials_caption.hpp"
#include "trials/report/trials_report.hpp"
#include "usage_error.hpp"

namespace bikeofc::cli {

void ReportKind<spec::TrialsComputation>::plot(storage::ResultStore& store,
                                               const storage::ExperimentRow& experiment,
                                               const PlotRequest& request) {
  const std::vector<storage::PointSummary> points = store.point_summaries(request.id);
  if (points.empty())
    throw std::runtime_error("experiment " + std::to_string(request.id) + " has no sweep points");
  const nlohmann::json spec = nlohmann::json::parse(experiment.spec_json);
  const std::vector<std::string>& axes = experiment.axes;
  if (axes.empty())
    throw UsageError("experiment " + std::to_string(request.id) +
                     " has no swept parameter to plot against");
  const std::string& x_axis = axes.front();

  // One series per combination of the other axes' values (a single series for one axis).
  // Zipped axes move together, so they make one series along the first, and the x label
  // names the others.
  const bool zipped = spec.value("combine", std::string("grid")) == "zip";
  std::string x_label = axis_label(x_axis);
  if (zipped && axes.size() > 1) {
    x_label += " (with";
    for (std::size_t i = 1; i < axes.size(); ++i)
      x_label += (i > 1 ? ", " : " ") + gnuplot_plain(axes[i]);
    x_label += ", zipped)";
  }
  std::map<std::string, std::vector<const storage::PointSummary*>> series;
  for (const auto& p : points) {
    std::string key;
    for (std::size_t i = 1; i < axes.size() && !zipped; ++i) {
      key += (key.empty() ? "" : ", ") + axes[i] + " = " +
             format_value(p.values.value(axes[i], nlohmann::json()));
    }
    series[key].push_back(&p);
  }

  const std::string& out = request.out;
  // Panel A's legend lists the series, three to a row (two at column width); the figure grows
  // with its rows so that a long legend never squeezes the panels. Panel B's legend names
  // the measures and their y axes once, in the series' colours of panel A.
  const FigureFrame probe = figure_frame(out, 9.0, 9.0, request.figure);
  const std::size_t per_row = probe.size.width < 5.0 ? 2 : 3;
  const std::size_t legend_rows = series.size() <= 1 ? 0 : (series.size() + per_row - 1) / per_row;
  const double height = 9.0 + (legend_rows > 2 ? 0.3 * static_cast<double>(legend_rows - 2) : 0.0);
  FigureFrame frame = figure_frame(out, 9.0, height, request.figure);
  const std::string data_file = out + ".dat";
  // Panel B: [W]'s balance metric where the model has one, else [M]'s measures.
  const bool balance = std::any_of(points.begin(), points.end(),
                                   [](const auto& p) { return p.balance_metric_trials > 0; });
  // [W] Fig 10(a) (Section IV-C): BM about 20 N m for most riders at tau_s = 0, about 30-60
  // N m at 230 ms; drawn where the x axis is that delay.
  const bool wang_reference = balance && x_axis == "steering_actuation_delay";
  // The tops of panel B's axes: the data's mean + sd, with the realism bounds inside.
  double lean_high = 0.0, curvature_high = 0.0, balance_high = wang_reference ? 60.0 : 0.0;
  {
    std::ofstream data(data_file);
    // Columns: x, skid %, CI low, CI high, lean mean, lean sd, curvature mean, curvature sd,
    // BM mean, BM sd.
    // An sd of fewer than two steady trials is undefined (NaN): the point is drawn, no bar.
    for (const auto& [name, members] : series) {
      data << "# " << (name.empty() ? "all" : name) << "\n";
      for (const auto* p : members) {
        data << gnuplot_number(p->values[x_axis].get<double>()) << ' '
             << gnuplot_number(p->skid_pct) << ' ' << gnuplot_number(p->skid_ci_low) << ' '
             << gnuplot_number(p->skid_ci_high) << ' ' << gnuplot_number(p->rms_cog_lean_mean)
             << ' ' << gnuplot_number(p->rms_cog_lean_sd) << ' '
             << gnuplot_number(p->max_curvature_mean) << ' ' << gnuplot_number(p->max_curvature_sd)
             << ' ' << gnuplot_number(p->balance_metric_mean) << ' '
             << gnuplot_number(p->balance_metric_sd) << "\n";
        const auto reach = [](double mean, double sd) {
          return std::isfinite(mean) ? mean + (std::isfinite(sd) ? sd : 0.0) : 0.0;
        };
        lean_high = std::max(lean_high, reach(p->rms_cog_lean_mean, p->rms_cog_lean_sd));
        curvature_high =
            std::max(curvature_high, reach(p->max_curvature_mean, p->max_curvature_sd));
        balance_high = std::max(balance_high, reach(p->balance_metric_mean, p->balance_metric_sd));
      }
      data << "\n\n";  // gnuplot data blocks, selected with `index`
    }
    // The last block: [W]'s values as x, centre, low, high.
    if (wang_reference) data << "# [W] Fig 10(a)\n0 20 20 20\n0.23 45 30 60\n\n\n";
  }
  constexpr double kComfortableLean = 0.2637;  // [rad], [M]'s realism bound
  constexpr double kSkidCurvature = 0.3969;    // [1/m]
  std::vector<double> xs;
  for (const auto& p : points) {
    if (p.values.contains(x_axis) && p.values[x_axis].is_number())
      xs.push_back(p.values[x_axis].get<double>());
  }
  const bool log_x = is_log_spaced(spec, x_axis, xs);
  const std::string title = request.title;
  const std::string caption = trials_caption(experiment, points, request.figure);
  write_caption_file(out, caption);
  frame = with_caption_room(frame, out, caption, request.figure);
  const std::string script_file = out + ".gp";
  {
    std::ofstream gp(script_file);
    const std::string data = gnuplot_quote(data_file);
    const double bottom = caption_margin(frame, caption, request.figure);
    // One line of text as a share of the figure's height; each panel keeps room under its
    // plot for the tick labels, the x label and its legend, which is placed there (at screen
    // coordinates) so that it covers neither the data nor the x label.
    const double line = 1.3 * frame.font / 72.0 / frame.size.height;
    const auto legend_room = [&](std::size_t rows) {
      return std::to_string(3.4 + 1.15 * static_cast<double>(rows));
    };
    gp << gnuplot_preamble(frame, out)
       // Two panels, one above the other, each with its legend under its x label.
       << "set multiplot"
       << (title.empty() ? std::string()
                         : " title " + gnuplot_lines({title}, title_width(frame, 1.2)) +
                               gnuplot_font(frame, 1.2))
       << "\n"
       << "set grid\nset lmargin 10\nset rmargin 10\n"
       << "set offsets graph 0.03, graph 0.03, 0, 0\n";
    if (log_x && !xs.empty()) {
      gp << "set logscale x\n"
         << log_tics("x", *std::min_element(xs.begin(), xs.end()),
                     *std::max_element(xs.begin(), xs.end()));
    }
    const double top =
        title.empty() ? 0.99 : 1.0 - 2.0 * 1.2 * frame.font / 72.0 / frame.size.height;
    const double half = (top - bottom) / 2.0;
    // Tick steps that leave room between the tick labels of a short panel.
    const double plot_inches = half * frame.size.height - 6.0 * 1.3 * frame.font / 72.0;
    const int most_tics = std::max(2, static_cast<int>(plot_inches * 72.0 / (2.0 * frame.font)));
    const double lean_top = axis_top(lean_high, {kComfortableLean});
    const double curvature_top = axis_top(curvature_high, {kSkidCurvature});
    gp << "set xlabel " << gnuplot_quote(x_label) << "\n"
       << "set size 1," << half << "\nset origin 0," << bottom + half << "\n"
       << "set bmargin " << legend_room(legend_rows) << "\n"
       << "set key at screen 0.5, screen " << bottom + half + 0.25 * line
       << " center bottom horizontal maxcols " << per_row << "\n"
       << "set title 'A: trials with skid (95% Wilson interval)'\n"
       << "set ylabel 'trials with skid [%]'\nset yrange [-2:102]\nset ytics 0, "
       << tic_step(100.0, most_tics) << "\n";
    gp << "plot ";
    std::size_t index = 0;
    for (const auto& [name, members] : series) {
      // A single series needs no legend: the y label names it (and a key there would sit
      // on the x label).
      gp << (index ? ", " : "") << data << " index " << index
         << " using 1:2:3:4 with yerrorlines lw 2 " << series_style(index)
         << (name.empty() ? std::string(" notitle")
                          : " title " + gnuplot_quote(gnuplot_plain(name)));
      ++index;
    }
    gp << "\n" << caption_lines(frame, caption, request.figure);  // once, with the last panel
    if (balance) {
      const double balance_top = axis_top(balance_high, {});
      gp << "set title \"B: [W]'s balance metric BM over every trial to its end (mean ± sd)\"\n"
         << "set size 1," << half << "\nset origin 0," << bottom << "\n"
         << "set yrange [0:" << balance_top << "]\nset ytics 0, "
         << tic_step(balance_top, most_tics) << "\n"
         << "set ylabel 'BM [N m]'\n"
         << "set bmargin " << legend_room(2) << "\n"
         << "set key at screen 0.5, screen " << bottom + 0.25 * line
         << " center bottom horizontal maxcols 1 samplen 2\n";
      gp << "plot ";
      for (index = 0; index < series.size(); ++index) {
        gp << (index ? ", " : "") << data << " index " << index
           << " using 1:9:10 with yerrorbars lw 2 " << series_colour(index) << " pt 0 notitle, "
           << data << " index " << index << " using 1:9 with linespoints lw 2 "
           << series_style(index) << " notitle";
      }
      if (wang_reference) {
        gp << ", " << data << " index " << series.size()
           << " using 1:2:3:4 with yerrorbars lw 3 pt 9 ps 2 lc 'black' title "
              "\"[W] Fig 10(a): 20 N m at 0 ms, 30-60 N m at 230 ms\"";
      }
      gp << "\nunset multiplot\n";
    } else {
      gp << "set title 'B: trials without skid (mean ± sd)'\n"
         << "set size 1," << half << "\nset origin 0," << bottom << "\n"
         << "set yrange [0:" << lean_top << "]\nset ytics 0, " << tic_step(lean_top, most_tics)
         << "\n"
         << "set ylabel 'RMS CoG lean [rad]'\n"
         << "set y2label 'max curvature [1/m]'\n"
         << "set y2range [0:" << curvature_top << "]\n"
         << "set ytics nomirror\nset y2tics 0, " << tic_step(curvature_top, most_tics) << "\n"
         << "set bmargin " << legend_room(per_row == 2 ? 4 : 2) << "\n"
         << "set key at screen 0.5, screen " << bottom + 0.25 * line
         << " center bottom horizontal maxcols " << (per_row == 2 ? 1 : 2) << "\n";
      gp << "plot ";
      // Lines and markers through every mean; bars only where the sd is defined (a row with an
      // undefined sd is skipped by `yerrorbars`, so no bar is drawn for it).
      for (index = 0; index < series.size(); ++index) {
        // The bars first, the markers over them (a bar's own point is drawn as none: pt 0).
        gp << (index ? ", " : "") << data << " index " << index
           << " using 1:5:6 with yerrorbars lw 2 " << series_colour(index) << " pt 0 notitle, "
           << data << " index " << index << " using 1:7:8 axes x1y2 with yerrorbars lw 2 "
           << series_colour(index) << " pt 0 notitle, " << data << " index " << index
           << " using 1:5 with linespoints lw 2 " << series_style(index) << " notitle, " << data
           << " index " << index << " using 1:7 axes x1y2 with linespoints lw 2 dt 2 "
           << series_style(index) << " notitle";
      }
      // The legend says which measure a line is and which y axis it is read on.
      gp << ", NaN with lines lw 2 lc 'black' title 'RMS CoG lean, left axis', "
         << "NaN with lines lw 2 dt 2 lc 'black' title 'max curvature, right axis', "
         << kComfortableLean
         << " with lines dt 3 lw 1.5 lc 'dark-red' title 'comfortable lean 0.2637 rad', "
         << kSkidCurvature
         << " axes x1y2 with lines dt 4 lw 1.5 lc 'dark-grey' title 'skid curvature 0.3969 1/m'\n"
         << "unset multiplot\n";
    }
  }
  run_gnuplot(script_file, {data_file}, request.figure);
}

}  // namespace bikeofc::cli
