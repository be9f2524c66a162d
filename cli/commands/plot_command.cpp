// `bikeofc plot ID [--db FILE] [--out FILE.png|.pdf|.svg] [--size WxH] [--font-size N]
// [--keep-script]`: the figure of one experiment, as its kind draws it (ReportKind's plot,
// kinds/<kind>/report/): of a trials experiment the paper-style figure ([M] Figs 6 to 9), of
// a stability experiment a stability map, of a threshold experiment its fitted curves, of a
// boundary experiment its boundaries in their plane.
// `--reference AXIS=VALUE` draws the differences to a reference point instead
// (difference_plot.hpp); `--boundary-of ID` draws other stability maps' boundaries over one.

#include <iostream>
#include <memory>
#include <optional>

#include "bikeofc/kinds/report_kinds.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "commands.hpp"
#include "difference_plot.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {
namespace {

struct PlotOptions {
  std::int64_t id = 0;
  std::string db = "bikeofc.db";
  std::string out;
  std::optional<std::string> title;  // --title; "" for none; unset: the experiment's name
  std::string reference;             // AXIS=VALUE: draw the differences to it (difference_plot.hpp)
  std::vector<std::int64_t> boundaries_of;  // stability maps whose boundaries to draw over it
  double confidence = 0.95;
  FigureOptions figure;
};

void run(const PlotOptions& options) {
  storage::ResultStore store(options.db, storage::OpenMode::read_only);
  const auto experiment = store.experiment(options.id);
  if (!experiment)
    throw UsageError("no experiment " + std::to_string(options.id) + " in " + options.db);
  const std::string out =
      options.out.empty() ? "experiment-" + std::to_string(options.id) + ".png" : options.out;
  if (!options.reference.empty()) {
    const bool differences =
        std::visit([]<class Kind>(const Kind&) { return ReportKind<Kind>::kDifferences; },
                   experiment->computation);
    if (!differences)
      throw UsageError("--reference: experiment " + std::to_string(options.id) + " is a " +
                       spec::kind_name(experiment->computation) +
                       " experiment; differences are taken between trials");
    if (experiment->axes.empty())
      throw UsageError("experiment " + std::to_string(options.id) +
                       " has no swept parameter to take differences along");
    plot_differences(store, *experiment,
                     {options.reference, out, options.title, options.confidence, options.figure});
    return;
  }
  const PlotRequest request{options.id,
                            options.db,
                            out,
                            options.title.value_or(experiment->name),
                            options.boundaries_of,
                            options.figure};
  std::visit([&]<class Kind>(const Kind&) { ReportKind<Kind>::plot(store, *experiment, request); },
             experiment->computation);
  std::cout << out << "\n";
}

}  // namespace

void register_plot_command(CLI::App& app) {
  auto* command =
      app.add_subcommand("plot", "Draw the paper-style figure of an experiment (PNG, PDF or SVG)");
  auto options = std::make_shared<PlotOptions>();
  command->add_option("ID", options->id, "Experiment id")->required();
  command->add_option("--db", options->db, "Result database")->capture_default_str();
  command->add_option("--out", options->out,
                      "Output figure (.png, .pdf or .svg); default experiment-ID.png");
  command->add_option("--title", options->title,
                      "Figure title (default: the experiment's name; '' for none)");
  command->add_option(
      "--reference", options->reference,
      "AXIS=VALUE (a number to 6 significant digits): draw each point's difference to "
      "the point with AXIS = VALUE "
      "and the same other values (skid probability, RMS lean, maximum "
      "curvature, with intervals; paired under common random numbers)");
  command->add_option(
      "--boundary-of", options->boundaries_of,
      "A stability map only: also draw the stable-region boundary (spectral abscissa 0) of "
      "experiment ID, a stability map over the same two axes (repeatable; [W] Fig 11 draws the "
      "mean and one-sd sets so)");
  command
      ->add_option("--confidence", options->confidence,
                   "Confidence level of the --reference intervals")
      ->check(CLI::Range(0.5, 0.9999))
      ->capture_default_str();
  add_figure_options(*command, options->figure);
  command->callback([options] { run(*options); });
}

}  // namespace bikeofc::cli
