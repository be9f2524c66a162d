#include "stability/report/stability_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "axis_label.hpp"
#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/core/stability_rate.hpp"
#include "conventions.hpp"
#include "experiment_captions.hpp"
#include "gnuplot.hpp"
#include "usage_error.hpp"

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

/// Where a rider's name goes, in graph coordinates (0 to 1 across the plot), and whether it is
/// far enough from its marker to need a leader line.
struct RiderLabel {
  double u = 0, v = 0;
  bool leader = false;
};

/// Places each rider's name beside its marker where it covers no other name and no marker
/// (greedily, nearest place first, eight directions on two rings), inside the plot. `marker`
/// and `text_width`, `text_height` (per character and line) are in graph units.
std::vector<RiderLabel> place_rider_labels(const std::vector<std::array<double, 2>>& at,
                                           const std::vector<std::string>& names, double marker,
                                           double text_width, double text_height) {
  struct Box {
    double u0, v0, u1, v1;
  };
  const auto overlaps = [](const Box& a, const Box& b) {
    return a.u0 < b.u1 && b.u0 < a.u1 && a.v0 < b.v1 && b.v0 < a.v1;
  };
  std::vector<Box> taken;
  for (const auto& [u, v] : at) taken.push_back({u - marker, v - marker, u + marker, v + marker});
  std::vector<RiderLabel> labels;
  for (std::size_t k = 0; k < at.size(); ++k) {
    const double w = text_width * static_cast<double>(names[k].size()) / 2 + 0.004;
    const double h = text_height / 2;
    RiderLabel best{at[k][0] + marker + w, at[k][1], false};
    bool placed = false;
    for (const double ring : {1.0, 2.2, 3.6}) {
      for (const auto& [du, dv] : std::vector<std::array<double, 2>>{
               {1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}}) {
        const double u = at[k][0] + du * (marker + w) * ring;
        const double v = at[k][1] + dv * (marker + h) * ring;
        const Box box{u - w, v - h, u + w, v + h};
        if (box.u0 < 0 || box.u1 > 1 || box.v0 < 0 || box.v1 > 1) continue;
        if (std::any_of(taken.begin(), taken.end(), [&](const Box& t) { return overlaps(box, t); }))
          continue;
        best = {u, v, ring > 1.0};
        taken.push_back(box);
        placed = true;
        break;
      }
      if (placed) break;
    }
    labels.push_back(best);
  }
  return labels;
}

/// The most stable and the least stable rate of the analysed points (infinite when none is).
std::pair<double, double> rate_extremes(const std::vector<storage::PointStabilityRow>& rows) {
  double lowest = INFINITY, highest = -INFINITY;
  for (const auto& row : rows) {
    const double rate = spectral_abscissa(row);
    if (!std::isfinite(rate)) continue;
    lowest = std::min(lowest, rate);
    highest = std::max(highest, rate);
  }
  return {lowest, highest};
}

/// [W]'s riders where both plotted axes are rider parameters (none otherwise).
std::vector<RiderMark> rider_marks(const std::vector<std::string>& axes) {
  std::vector<RiderMark> riders;
  if (axes.size() < 2) return riders;
  for (core::RiderSubject subject : core::rider_subjects) {
    const core::PdRider rider = core::wang_yi_liu_subject(subject);
    const double x = value_of(rider, axes[0]), y = value_of(rider, axes[1]);
    if (std::isfinite(x) && std::isfinite(y)) riders.push_back({x, y, core::to_string(subject)});
  }
  return riders;
}

}  // namespace

std::string stability_caption(const storage::ExperimentRow& experiment,
                              const std::vector<storage::PointStabilityRow>& rows,
                              const FigureOptions& figure) {
  const auto [lowest, highest] = rate_extremes(rows);
  const bool map = experiment.axes.size() >= 2;
  char range[200];
  std::snprintf(range, sizeof range,
                "colour: spectral abscissa [1/s], white at 0 (the stability boundary), from the "
                "data's most stable %.3g 1/s (blue) to its least stable %.3g 1/s (red)",
                std::isfinite(lowest) ? lowest : NAN, std::isfinite(highest) ? highest : NAN);
  return figure_caption(
      {experiment.name, fixed_parameters(experiment), map ? std::string(range) : "",
       rider_marks(experiment.axes).empty() ? "" : "rings: [W]'s riders by name"},
      conventions_line(experiment), figure);
}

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
  // A diverging scale centred on 0 (white) that spans the data on both sides: the most stable
  // rate is the deepest blue, the most unstable the deepest red, so that neither side
  // saturates (a map whose rates are mostly unstable still shows their gradation).
  const auto [lowest, highest] = rate_extremes(rows);
  const double span = std::isfinite(lowest) ? std::max(highest, 0.0) - std::min(lowest, 0.0) : 1.0;
  // A side the data does not reach keeps a sliver of the scale, so that 0 stays white.
  const double floor_side = std::max(span, 1e-9) * 0.02;
  const double colour_low = -std::max(std::isfinite(lowest) ? -lowest : 1.0, floor_side);
  const double colour_high = std::max(std::isfinite(highest) ? highest : 1.0, floor_side);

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
  // [W]'s riders, where both plotted axes are rider parameters: a ring each, its name placed
  // beside it clear of the others (their published gains lie close together).
  const std::vector<RiderMark> riders = rider_marks(axes);
  if (map) {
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
  const double width_in = 5.6 * columns + 0.8, height_in = 5.2 * panel_rows + 1.1;
  FigureFrame frame = figure_frame(out, width_in, height_in, figure);
  const std::string caption = stability_caption(experiment, rows, figure);
  write_caption_file(out, caption);
  frame = with_caption_room(frame, out, caption, figure);
  const std::string script_file = out + ".gp";
  {
    std::ofstream gp(script_file);
    for (std::size_t k = 0; k < boundary_grids.size(); ++k) {
      gp << "set contour base\nunset surface\nset cntrparam levels discrete 0\n"
         << "set table " << gnuplot_quote(boundary_lines[k]) << "\nsplot "
         << gnuplot_quote(boundary_grids[k]) << " using 1:2:3 with lines notitle\n"
         << "unset table\nunset contour\nset surface\n";
    }
    const double bottom = caption_margin(frame, caption, figure);
    gp << gnuplot_preamble(frame, out) << "set multiplot layout " << panel_rows << "," << columns
       << (title.empty() ? std::string()
                         : " title " + gnuplot_lines({title}, title_width(frame, 1.2)) +
                               gnuplot_font(frame, 1.2))
       << (bottom > 0
               ? " margins screen 0.1, screen 0.84, screen " +
                     std::to_string(bottom + 6.0 * 1.3 * frame.font / 72.0 / frame.size.height) +
                     ", screen 0.9"
               : std::string())
       << "\n"
       << "set xlabel " << gnuplot_quote(axis_label(axes[0])) << "\n";
    if (map) {
      gp << "set ylabel " << gnuplot_quote(axis_label(axes[1])) << "\n"
         << "set palette defined (" << colour_low << " '#2166ac', " << 0.02 * colour_low
         << " '#d1e5f0', 0 'white', " << 0.02 * colour_high << " '#fddbc7', " << colour_high
         << " '#b2182b')\n"
         << "set cbrange [" << colour_low << ":" << colour_high << "]\n"
         << "set cblabel 'spectral abscissa [1/s] (< 0: stable)' offset 1.5,0\n"
         << "set key below horizontal\nset tics out\nset autoscale fix\n"
         << "set rmargin 16\n";  // room for the colour box's label
    } else {
      gp << "set ylabel 'spectral abscissa [1/s] (< 0: stable)'\nset grid\nset key below\n";
    }
    int index = 0;
    for (const auto& [name, members] : panels) {
      gp << "set title " << gnuplot_quote(gnuplot_plain(name)) << gnuplot_font(frame, 1.0) << "\n";
      // The caption under the figure, drawn once: with the last panel.
      if (index + 1 == static_cast<int>(panels.size())) gp << caption_lines(frame, caption, figure);
      const std::string data = gnuplot_quote(data_file) + " index " + std::to_string(index);
      if (map) {
        // A full grid draws as an image; anything else as coloured squares.
        std::set<double> xs, ys;
        for (const auto* row : members) {
          xs.insert(row->values[axes[0]].get<double>());
          ys.insert(row->values[axes[1]].get<double>());
        }
        const bool grid = xs.size() * ys.size() == members.size() && xs.size() > 1 && ys.size() > 1;
        if (!riders.empty() && xs.size() > 1 && ys.size() > 1) {
          // The plot's extent in inches, less its margins and colour box; the names' text in
          // graph units of it.
          const double plot_width = frame.size.width / columns - 16.0 * 0.6 * frame.font / 72.0 -
                                    10.0 * 0.6 * frame.font / 72.0;
          const double plot_height =
              frame.size.height * (1.0 - bottom) / panel_rows - 7.0 * 1.2 * frame.font / 72.0;
          const double x0 = *xs.begin(), x1 = *xs.rbegin(), y0 = *ys.begin(), y1 = *ys.rbegin();
          std::vector<std::array<double, 2>> at;
          std::vector<std::string> names;
          std::vector<std::size_t> shown;
          for (std::size_t k = 0; k < riders.size(); ++k) {
            const double u = (riders[k].x - x0) / (x1 - x0), v = (riders[k].y - y0) / (y1 - y0);
            if (u < 0 || u > 1 || v < 0 || v > 1) continue;  // outside this map
            at.push_back({u, v});
            names.push_back(riders[k].name);
            shown.push_back(k);
          }
          const double marker = 0.07 * frame.line_scale / std::max(plot_width, 0.5);
          const auto labels = place_rider_labels(
              at, names, marker, 0.62 * frame.font / 72.0 / std::max(plot_width, 0.5),
              1.25 * frame.font / 72.0 / std::max(plot_height, 0.5));
          for (std::size_t i = 0; i < labels.size(); ++i) {
            const std::size_t k = shown[i];
            gp << "set label " << 800 + k << " " << gnuplot_quote(riders[k].name) << " at graph "
               << labels[i].u << ", graph " << labels[i].v << " center front"
               << gnuplot_font(frame, 1.0) << "\n";
            if (labels[i].leader)
              gp << "set arrow " << 800 + k << " from " << riders[k].x << "," << riders[k].y
                 << " to graph " << labels[i].u << ", graph " << labels[i].v
                 << " nohead lw 0.6 lc 'black' front\n";
          }
        }
        gp << "plot " << data
           << (grid ? " using 1:2:3 with image notitle"
                    : " using 1:2:3 with points pt 5 ps 1.5*S palette notitle");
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
        // The riders: a black ring each (visible on both ends of the palette), its name
        // beside it where no other name or marker is (place_rider_labels).
        if (!riders.empty()) {
          gp << ", " << gnuplot_quote(riders_file)
             << " using 1:2 with points pt 6 ps 1.2*S lw 1.5 lc 'black' notitle";
        }
        gp << "\n";
        for (std::size_t k = 0; k < riders.size(); ++k)
          gp << "unset label " << 800 + k << "\nunset arrow " << 800 + k << "\n";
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
