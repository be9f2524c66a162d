// `bikeofc plot-trace FILE.csv --out FILE.png|.pdf|.svg [figure options]`: the time series of
// one trial, four panels; the skid threshold drawn inside the curvature panel's range.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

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
  {
    std::ofstream script(script_file);
    script << gnuplot_preamble(frame, out)
           << "set datafile separator ','\n"
           // The curvature panel's range: the data's and the skid threshold's, the threshold
           // well inside it (never on the frame).
           << "stats " << data << " using 'curvature' nooutput\n"
           << "K = " << options.max_curvature << "\n"
           << "M = 1.12 * (abs(STATS_min) > abs(STATS_max) ? abs(STATS_min) : abs(STATS_max))\n"
           << "M = M > 1.12 * K ? M : 1.12 * K\n"
           << "set key outside right top\n"
           << "set grid\n"
           << "set lmargin 12\nset rmargin 28\n"
           << "set multiplot layout 4,1"
           << (title.empty()
                   ? std::string()
                   : " title " + gnuplot_quote(gnuplot_plain(title)) + gnuplot_font(frame, 1.2))
           << "\n"
           << "set ylabel 'lean angle [rad]'\n"
           << "plot " << data
           << " using 't':'phi1' with lines lw 1.5 title 'lower body {/Symbol f}_1', "
           << "'' using 't':'phi2' with lines lw 1.5 title 'upper body {/Symbol f}_2', "
           << "'' using 't':'cog_lean' with lines lw 2 title 'combined CoG {/Symbol q}_c', "
           << "'' using 't':'phi1_hat' with lines dt 2 title 'estimate of {/Symbol f}_1'\n"
           << "set ylabel 'steering'\n"
           << "plot " << data
           << " using 't':'delta' with lines lw 1.5 title 'angle {/Symbol d} [rad]', "
           << "'' using 't':'delta_rate' with lines lw 1 title 'rate d{/Symbol d}/dt [rad/s]', "
           << "'' using 't':'delta_hat' with lines dt 2 title 'estimate of {/Symbol d} [rad]'\n"
           << "set ylabel 'torque [N m]'\n"
           << "plot " << data
           << " using 't':'steer_torque' with lines title 'steering T_{/Symbol d}', "
           << "'' using 't':'hip_torque' with lines title 'hip T_{/Symbol f}'\n"
           << caption_lines(frame, caption, options.figure)  // once, with the last panel
           << "set ylabel 'curvature [1/m]'\nset xlabel 'time [s]'\nset yrange [-M:M]\n"
           << "plot " << data
           << " using 't':'curvature' with lines lw 1.5 title 'path curvature {/Symbol k}', "
           << options.max_curvature << " with lines dt 3 lc 'red' title 'skid threshold', "
           << -options.max_curvature << " with lines dt 3 lc 'red' notitle\n"
           << "unset multiplot\n";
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
