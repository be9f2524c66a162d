// `bikeofc boundary --x NAME=LOW:HIGH --y NAME=LOW:HIGH [point options] [--coarse N]
// [--levels L] [--check-grid] [--format table|json] [--out FIG]`: the stable region's
// boundary in a plane of two parameters, traced (analysis/boundary_tracing.hpp) on the
// spectral abscissa a stability map colours (core/stability_rate.hpp), at the resolution of a
// (N - 1) 2^L + 1 grid per axis with a fraction of its evaluations. --check-grid evaluates
// that whole grid too and counts the points the trace classifies otherwise.

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bikeofc/analysis/boundary_tracing.hpp"
#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/stability_rate.hpp"
#include "boundary/report/boundary_plot.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "point_options.hpp"

namespace bikeofc::cli {
namespace {

struct PlaneAxisOption {
  std::string text;  // NAME=LOW:HIGH
  const core::Parameter* parameter = nullptr;
  analysis::PlaneRange range;
};

struct BoundaryOptions {
  PointOptions point;
  PlaneAxisOption x, y;
  analysis::BoundaryTracingSettings settings;
  bool check_grid = false;
  std::string format = "table";
  std::string out;
  FigureOptions figure;
};

// NAME=LOW:HIGH, a numeric sweepable registry parameter with both ends in its range.
void parse_axis(const std::string& option, PlaneAxisOption& axis) {
  const auto equals = axis.text.find('='), colon = axis.text.find(':');
  if (equals == std::string::npos || colon == std::string::npos || colon < equals)
    throw UsageError(option + " " + axis.text + ": expected NAME=LOW:HIGH, e.g. kb1=0:30");
  const std::string name = axis.text.substr(0, equals);
  axis.parameter = core::find_parameter(name);
  if (!axis.parameter || axis.parameter->type != core::ParameterType::number ||
      !axis.parameter->sweepable)
    throw UsageError(option + ": " + name + " is not a numeric sweepable parameter");
  try {
    axis.range.low = std::stod(axis.text.substr(equals + 1, colon - equals - 1));
    axis.range.high = std::stod(axis.text.substr(colon + 1));
  } catch (const std::exception&) {
    throw UsageError(option + " " + axis.text + ": LOW and HIGH must be numbers");
  }
  for (double end : {axis.range.low, axis.range.high}) {
    if (!axis.parameter->range.contains(end))
      throw UsageError(option + ": " + name + " = " + std::to_string(end) + " is outside " +
                       axis.parameter->range.describe());
  }
  if (!(axis.range.high > axis.range.low))
    throw UsageError(option + " " + axis.text + ": HIGH must be above LOW");
}

void run(const BoundaryOptions& options) {
  BoundaryOptions parsed = options;
  parse_axis("--x", parsed.x);
  parse_axis("--y", parsed.y);
  if (parsed.x.parameter == parsed.y.parameter) throw UsageError("--x and --y name one parameter");
  const core::PointSpec base = resolve_point(options.point);
  // Each evaluation is a stability point as a map's: the same number for the same point.
  const auto rate = [&](double x, double y) {
    core::PointSpec point = base;
    parsed.x.parameter->set_number(point, x);
    parsed.y.parameter->set_number(point, y);
    return core::stability_rate(core::point_stability(point));
  };
  analysis::TracedBoundary traced;
  try {
    traced = analysis::trace_boundary(rate, parsed.x.range, parsed.y.range, parsed.settings);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--coarse, --levels: ") + error.what());
  }
  const int n = traced.lattice_points;
  std::optional<long> disagreeing;
  if (parsed.check_grid) {
    // The grid the trace stands for, every point evaluated, by the tracer's own coordinates.
    long wrong = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double value = rate(analysis::lattice_coordinate(parsed.x.range, i, n),
                                  analysis::lattice_coordinate(parsed.y.range, j, n));
        wrong += (value < 0.0) != traced.lattice_stable[static_cast<std::size_t>(i) * n + j];
      }
    }
    disagreeing = wrong;
  }
  const std::string plane =
      std::string(parsed.x.parameter->name) + " x " + std::string(parsed.y.parameter->name);
  if (is_json_format(parsed.format)) {
    nlohmann::json out{{"x", parsed.x.parameter->name},
                       {"y", parsed.y.parameter->name},
                       {"lattice_points", n},
                       {"grid_evaluations", n * n},
                       {"evaluations", traced.samples.size()},
                       {"polylines", traced.polylines}};
    if (disagreeing) out["grid_points_classified_otherwise"] = *disagreeing;
    std::cout << out.dump() << "\n";
  } else {
    std::size_t vertices = 0;
    for (const auto& line : traced.polylines) vertices += line.size();
    std::cout << "boundary in " << plane << ": " << traced.polylines.size() << " polyline(s), "
              << vertices << " vertices\n"
              << "evaluations: " << traced.samples.size() << " for the resolution of a " << n
              << " x " << n << " grid (" << n * n << " points, "
              << static_cast<double>(n * n) / static_cast<double>(traced.samples.size())
              << " times as many)\n";
    if (disagreeing)
      std::cout << "grid check: " << *disagreeing << " of " << n * n
                << " grid points classified otherwise by the trace\n";
  }
  if (!parsed.out.empty()) {
    plot_boundaries(
        {std::string(parsed.x.parameter->name), std::string(parsed.y.parameter->name),
         parsed.x.range, parsed.y.range},
        {{"", traced.samples, traced.polylines}}, parsed.out, "stable-region boundary, " + plane,
        figure_caption({"stable-region boundary (spectral abscissa 0) in the plane " + plane,
                        std::to_string(traced.samples.size()) +
                            " stability analyses for the resolution of a " + std::to_string(n) +
                            " x " + std::to_string(n) + " grid"},
                       "", parsed.figure),
        parsed.figure);
    std::cout << parsed.out << "\n";
  }
}

}  // namespace

void register_boundary_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "boundary",
      "Trace the stable region's boundary in a plane of two parameters (no grid, no simulation)");
  auto options = std::make_shared<BoundaryOptions>();
  command->add_option("--x", options->x.text, "NAME=LOW:HIGH: the first parameter and its range")
      ->required();
  command->add_option("--y", options->y.text, "NAME=LOW:HIGH: the second parameter and its range")
      ->required();
  command
      ->add_option("--coarse", options->settings.coarse_points,
                   "Points per axis of the coarse grid; a region smaller than its spacing can be "
                   "missed")
      ->check(CLI::Range(2, 1025))
      ->capture_default_str();
  command
      ->add_option("--levels", options->settings.levels,
                   "Halvings of the coarse spacing near the boundary: the resolution of a "
                   "(coarse - 1) 2^levels + 1 grid")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  command->add_flag("--check-grid", options->check_grid,
                    "Also evaluate that whole grid and count the points the trace classifies "
                    "otherwise");
  add_format_option(*command, options->format, {"table"}, "one object, with the polylines");
  command->add_option("--out", options->out,
                      "Draw the evaluations and the boundary (.png, .pdf or .svg)");
  add_figure_options(*command, options->figure);
  add_point_options(*command, options->point);
  command->callback([options] { run(*options); });
}

}  // namespace bikeofc::cli
