#include "boundary/report/boundary_plot.hpp"

#include <fstream>

#include "axis_label.hpp"

namespace bikeofc::cli {

void plot_boundaries(const PlaneAxes& axes, const std::vector<PlaneBoundary>& boundaries,
                     const std::string& out, const std::string& title, const std::string& caption,
                     const FigureOptions& figure) {
  const bool one = boundaries.size() == 1;
  std::vector<std::string> files;
  const std::string samples_file = out + ".samples.dat";
  if (one) {
    std::ofstream samples(samples_file);
    for (const auto& s : boundaries.front().samples)
      samples << gnuplot_number(s.x) << ' ' << gnuplot_number(s.y) << ' ' << (s.stable ? 1 : 0)
              << "\n";
    files.push_back(samples_file);
  }
  for (std::size_t k = 0; k < boundaries.size(); ++k) {
    const std::string lines_file = out + ".lines" + std::to_string(k) + ".dat";
    std::ofstream lines(lines_file);
    for (const auto& line : boundaries[k].polylines) {
      for (const auto& [x, y] : line)
        lines << gnuplot_number(x) << ' ' << gnuplot_number(y) << "\n";
      lines << "\n";
    }
    // gnuplot refuses a file without points; one far outside the plot stands for none.
    if (boundaries[k].polylines.empty()) lines << "NaN NaN\n";
    files.push_back(lines_file);
  }
  const std::string script_file = out + ".gp";
  {
    std::ofstream gp(script_file);
    const FigureFrame frame =
        with_caption_room(figure_frame(out, 8.0, 7.0, figure), out, caption, figure);
    write_caption_file(out, caption);
    const double bottom = caption_margin(frame, caption, figure);
    gp << gnuplot_preamble(frame, out) << caption_lines(frame, caption, figure) << "set size 1,"
       << 1.0 - bottom << "\nset origin 0," << bottom << "\n"
       << (title.empty() ? std::string("unset title")
                         : "set title " + gnuplot_lines({title}, title_width(frame, 1.1)) +
                               gnuplot_font(frame, 1.1))
       << "\nset xlabel " << gnuplot_quote(axis_label(axes.x)) << "\nset ylabel "
       << gnuplot_quote(axis_label(axes.y)) << "\nset xrange [" << axes.x_range.low << ":"
       << axes.x_range.high << "]\n"
       << "set yrange [" << axes.y_range.low << ":" << axes.y_range.high << "]\n"
       << "set key below horizontal\nset tics out\nplot ";
    if (one) {
      gp << gnuplot_quote(samples_file)
         << " using 1:($3 == 1 ? $2 : NaN) with points pt 7 ps 0.4*S lc rgb '#2166ac' title "
            "'evaluated: stable', "
         << gnuplot_quote(samples_file)
         << " using 1:($3 == 0 ? $2 : NaN) with points pt 7 ps 0.4*S lc rgb '#d6604d' title "
            "'evaluated: unstable', ";
    }
    for (std::size_t k = 0; k < boundaries.size(); ++k) {
      const std::string& name = boundaries[k].name;
      gp << (k > 0 ? ", " : "") << gnuplot_quote(files[one ? k + 1 : k])
         << " using 1:2 with lines lw 2 "
         << (one ? std::string("lc 'black'") : "lc " + std::to_string(k + 1)) << " title "
         << gnuplot_quote(gnuplot_plain(name.empty() ? "boundary" : name));
    }
    gp << "\n";
  }
  run_gnuplot(script_file, files, figure);
}

}  // namespace bikeofc::cli
