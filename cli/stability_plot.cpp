#include "stability_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "axis_label.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/core/stability_rate.hpp"
#include "commands.hpp"
#include "conventions.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {
namespace {

// The spectral abscissa [1/s] of a point's loop (core/stability_rate.hpp), NaN if not analysed.
double spectral_abscissa(const storage::PointStabilityRow& row) {
  return row.stability ? core::stability_rate(*row.stability) : NAN;
}

double value_of(const core::PdRider& rider, const std::string& name) {
  const core::PdRiderGains& k = rider.gains;
  const core::PdRiderDelays& d = rider.delays;
  const std::map<std::string, double> values{
      {"kh0", k.kh0},   {"kh1", k.kh1},   {"kh2", k.kh2},  {"kh3", k.kh3}, {"kh4", k.kh4},
      {"kb1", k.kb1},   {"kb2", k.kb2},   {"kb3", k.kb3},  {"kb4", k.kb4}, {"tau1", d.tau1},
      {"tau2", d.tau2}, {"tau3", d.tau3}, {"tau4", d.tau4}};
  const auto found = values.find(name);
  return found == values.end() ? NAN : found->second;
}

// The parameters an experiment holds fixed, as "name value" pairs for the subtitle: the
// model, the spec's "parameters" and its time step (the swept axes are on the figure).
std::string fixed_parameters(const storage::ExperimentRow& experiment) {
  const nlohmann::json spec = nlohmann::json::parse(experiment.spec_json);
  std::string text = "fixed: model " + spec.value("model", std::string("sdp"));
  const nlohmann::json parameters = spec.value("parameters", nlohmann::json::object());
  for (const auto& [name, value] : parameters.items()) {
    if (std::find(experiment.axes.begin(), experiment.axes.end(), name) != experiment.axes.end())
      continue;
    text += ", " + name + " " + (value.is_string() ? value.get<std::string>() : value.dump());
  }
  if (spec.contains("dt")) text += ", dt " + spec["dt"].dump() + " s";
  return text;
}

// A map's rates as gnuplot grid data (one block per value of the first axis, in the row
// order of the store, which sweeps the second axis fastest), for contouring.
void write_rate_grid(const std::vector<storage::PointStabilityRow>& rows,
                     const std::vector<std::string>& axes, const std::string& file) {
  std::ofstream data(file);
  double previous_x = NAN;
  for (const auto& row : rows) {
    const double x = row.values[axes[0]].get<double>();
    if (std::isfinite(previous_x) && x != previous_x) data << "\n";
    previous_x = x;
    data << gnuplot_number(x) << ' ' << gnuplot_number(row.values[axes[1]].get<double>()) << ' '
         << gnuplot_number(spectral_abscissa(row)) << "\n";
  }
}

struct RiderMark {
  double x, y;
  std::string name;
};

}  // namespace

void plot_stability_map(const storage::ExperimentRow& experiment,
                        const std::vector<storage::PointStabilityRow>& rows, const std::string& out,
                        const std::string& title, const FigureOptions& figure,
                        const std::vector<BoundaryOverlay>& overlays) {
  const std::vector<std::string>& axes = experiment.axes;
  if (axes.empty())
    throw UsageError("experiment " + std::to_string(experiment.id) +
                     " has no swept parameter to plot");
  for (const auto& row : rows) {
    for (const auto& axis : axes) {
      if (!row.values.contains(axis) || !row.values[axis].is_number()) {
        throw UsageError("axis " + axis + " is not numeric; a stability map needs numeric axes");
      }
    }
  }
  const bool map = axes.size() >= 2;
  // Panels: one per combination of the axes after the plotted ones.
  std::map<std::string, std::vector<const storage::PointStabilityRow*>> panels;
  for (const auto& row : rows) {
    std::string key;
    for (std::size_t i = map ? 2 : 1; i < axes.size(); ++i) {
      key += (key.empty() ? "" : ", ") + axes[i] + " = " + row.values[axes[i]].dump();
    }
    panels[key].push_back(&row);
  }
  if (!overlays.empty() && (!map || panels.size() != 1))
    throw UsageError("--boundary-of: experiment " + std::to_string(experiment.id) +
                     " must be a single map over two axes to draw other boundaries over it");
  // The colour scale spans the stable side's rates, so that the stable region shows with its
  // depth (its rates are often a tenth of the unstable ones); larger rates saturate, and the
  // subtitle says so with the data's own range.
  double most_stable = 0.0, largest = 0.0, highest = -INFINITY;
  for (const auto& row : rows) {
    const double rate = spectral_abscissa(row);
    if (!std::isfinite(rate)) continue;
    most_stable = std::min(most_stable, rate);
    largest = std::max(largest, std::abs(rate));
    highest = std::max(highest, rate);
  }
  const double colour_limit =
      most_stable < 0 ? std::max(-most_stable, 0.05) : (largest > 0 ? largest : 1.0);

  const std::string data_file = out + ".dat";
  const std::string riders_file = out + ".riders.dat";
  {
    std::ofstream data(data_file);
    for (const auto& [name, members] : panels) {
      data << "# " << (name.empty() ? "all" : name) << "\n";
      double previous_x = NAN;
      for (const auto* row : members) {
        const double x = row->values[axes[0]].get<double>();
        if (map && std::isfinite(previous_x) && x != previous_x) data << "\n";  // a new scan line
        previous_x = x;
        data << gnuplot_number(x) << ' ';
        if (map) data << gnuplot_number(row->values[axes[1]].get<double>()) << ' ';
        data << gnuplot_number(spectral_abscissa(*row)) << "\n";
      }
      data << "\n\n";
    }
  }
  // [W]'s riders, where both plotted axes are rider parameters: a marker shape each, named
  // in the legend (their published gains lie close together: text labels would overlap).
  std::vector<RiderMark> riders;
  if (map) {
    for (core::RiderSubject subject : core::rider_subjects) {
      const core::PdRider rider = core::wang_yi_liu_subject(subject);
      const double x = value_of(rider, axes[0]), y = value_of(rider, axes[1]);
      if (std::isfinite(x) && std::isfinite(y)) riders.push_back({x, y, core::to_string(subject)});
    }
    std::ofstream data(riders_file);
    for (const RiderMark& rider : riders)
      data << gnuplot_number(rider.x) << ' ' << gnuplot_number(rider.y) << ' ' << rider.name
           << "\n";
  }
  // Boundaries: each map's grid of rates, contoured by gnuplot at 0 into a table of lines.
  std::vector<std::string> boundary_names, boundary_grids, boundary_lines;
  if (!overlays.empty()) {
    std::vector<const std::vector<storage::PointStabilityRow>*> maps{&rows};
    boundary_names.push_back(experiment.name);
    for (const BoundaryOverlay& overlay : overlays) {
      maps.push_back(&overlay.rows);
      boundary_names.push_back(overlay.name);
    }
    for (std::size_t k = 0; k < maps.size(); ++k) {
      boundary_grids.push_back(out + ".boundary" + std::to_string(k) + ".dat");
      boundary_lines.push_back(out + ".boundary" + std::to_string(k) + ".lines");
      write_rate_grid(*maps[k], axes, boundary_grids.back());
    }
  }
  const int columns = static_cast<int>(std::min<std::size_t>(panels.size(), 3));
  const int panel_rows = static_cast<int>((panels.size() + columns - 1) / columns);
  const int width = 560 * columns + 80;
  const std::string terminal = gnuplot_terminal(out, width, 520 * panel_rows + 110, figure);
  char range[160];
  std::snprintf(range, sizeof range,
                "colour: spectral abscissa [1/s] from %.3g (blue) to %.3g (red), 0 white; "
                "the data's largest is %.3g",
                -colour_limit, colour_limit, highest);
  std::vector<std::string> subtitles{title, fixed_parameters(experiment),
                                     conventions_line(experiment)};
  if (map)
    subtitles.push_back(std::string(range) + (highest > colour_limit ? ", beyond saturates" : ""));
  const std::string script_file = out + ".gp";
  {
    std::ofstream gp(script_file);
    for (std::size_t k = 0; k < boundary_grids.size(); ++k) {
      gp << "set contour base\nunset surface\nset cntrparam levels discrete 0\n"
         << "set table " << gnuplot_quote(boundary_lines[k]) << "\nsplot "
         << gnuplot_quote(boundary_grids[k]) << " using 1:2:3 with lines notitle\n"
         << "unset table\nunset contour\nset surface\n";
    }
    gp << "set terminal " << terminal << "\nset output " << gnuplot_quote(out) << "\n"
       << "set multiplot layout " << panel_rows << "," << columns << " title "
       << gnuplot_lines(subtitles, title_width(width, figure, 1.2)) << gnuplot_font(figure, 1.2)
       << "\n"
       << "set xlabel " << gnuplot_quote(axis_label(axes[0])) << "\n";
    if (map) {
      gp << "set ylabel " << gnuplot_quote(axis_label(axes[1])) << "\n"
         << "set palette defined (-1 '#2166ac', -0.02 '#d1e5f0', 0 'white', 0.02 '#fddbc7', 1 "
            "'#b2182b')\n"
         << "set cbrange [" << -colour_limit << ":" << colour_limit << "]\n"
         << "set cblabel 'spectral abscissa [1/s] (< 0: stable)'\n"
         << "set key below horizontal\nset tics out\nset autoscale fix\n"
         << "set rmargin 16\n";  // room for the colour box's label
    } else {
      gp << "set ylabel 'spectral abscissa [1/s] (< 0: stable)'\nset grid\nset key below\n";
    }
    int index = 0;
    for (const auto& [name, members] : panels) {
      gp << "set title " << gnuplot_quote(gnuplot_plain(name)) << gnuplot_font(figure, 1.0) << "\n";
      const std::string data = gnuplot_quote(data_file) + " index " + std::to_string(index);
      if (map) {
        // A full grid draws as an image; anything else as coloured squares.
        std::set<double> xs, ys;
        for (const auto* row : members) {
          xs.insert(row->values[axes[0]].get<double>());
          ys.insert(row->values[axes[1]].get<double>());
        }
        const bool grid = xs.size() * ys.size() == members.size() && xs.size() > 1 && ys.size() > 1;
        gp << "plot " << data
           << (grid ? " using 1:2:3 with image notitle"
                    : " using 1:2:3 with points pt 5 ps 1.5 palette notitle");
        // [W] Fig 11's styles: the map's own boundary solid, the others dotted and dashed.
        static constexpr const char* boundary_styles[] = {
            "lw 2.5 lc rgb '#d62728' dt 1", "lw 2.5 lc rgb '#2ca02c' dt 3",
            "lw 2.5 lc rgb '#1f77b4' dt 2", "lw 2.5 lc rgb '#9467bd' dt 4",
            "lw 2.5 lc rgb '#8c564b' dt 5"};
        for (std::size_t k = 0; k < boundary_lines.size(); ++k) {
          gp << ", " << gnuplot_quote(boundary_lines[k]) << " using 1:2 with lines "
             << boundary_styles[k % std::size(boundary_styles)] << " title "
             << gnuplot_quote(gnuplot_plain("boundary: " + boundary_names[k]));
        }
        // Filled and open shapes that stay visible on both ends of the palette.
        static constexpr int rider_markers[] = {7, 5, 9, 11, 13, 6, 4, 8, 10, 12};
        for (std::size_t k = 0; k < riders.size(); ++k) {
          gp << ", " << gnuplot_quote(riders_file) << " every ::" << k << "::" << k
             << " using 1:2 with points pt " << rider_markers[k % std::size(rider_markers)]
             << " ps 1.6 lc 'black' title " << gnuplot_quote("rider " + riders[k].name);
        }
        gp << "\n";
      } else {
        gp << "plot " << data
           << " using 1:2 with linespoints lw 2 pt 7 title 'spectral abscissa', 0 with lines dt 2 "
              "lc "
           << "'black' title 'stability boundary'\n";
      }
      ++index;
    }
    gp << "unset multiplot\n";
  }
  std::vector<std::string> data_files{data_file};
  if (!riders.empty()) data_files.push_back(riders_file);
  data_files.insert(data_files.end(), boundary_grids.begin(), boundary_grids.end());
  data_files.insert(data_files.end(), boundary_lines.begin(), boundary_lines.end());
  run_gnuplot(script_file, data_files, figure);
}

}  // namespace bikeofc::cli
