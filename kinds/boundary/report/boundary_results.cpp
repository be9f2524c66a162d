#include "boundary/report/boundary_results.hpp"

#include <nlohmann/json.hpp>

#include "bikeofc/core/stability_rate.hpp"
#include "conventions.hpp"
#include "experiment_captions.hpp"
#include "json_output.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::ordered_json;

const spec::BoundaryComputation& boundary_of(const storage::ExperimentRow& experiment) {
  return std::get<spec::BoundaryComputation>(experiment.computation);
}

/// The axes of the grid points: the sweep's axes but the plane's two.
std::vector<std::string> grid_axes(const storage::ExperimentRow& experiment) {
  const auto& boundary = boundary_of(experiment);
  std::vector<std::string> axes;
  for (const std::string& axis : experiment.axes)
    if (axis != boundary.x && axis != boundary.y) axes.push_back(axis);
  return axes;
}

std::size_t vertices(const storage::StoredBoundary& row) {
  std::size_t count = 0;
  for (const auto& line : row.polylines) count += line.size();
  return count;
}

}  // namespace

ordered_json boundary_row_json(const storage::ExperimentRow& experiment,
                               const storage::StoredBoundary& row) {
  const auto& boundary = boundary_of(experiment);
  ordered_json line;
  line["grid_point"] = row.grid_point;
  for (const auto& axis : grid_axes(experiment))
    line[axis] = row.values.contains(axis) ? row.values[axis] : nlohmann::json();
  line["x"] = boundary.x;
  line["y"] = boundary.y;
  line["status"] = row.status;
  line["level"] = row.level;
  line["evaluations"] = row.evaluations;
  line["lattice_points"] = row.lattice_points;
  line["stable_fraction"] = json_number(row.stable_fraction);
  line["polylines"] = row.polylines;
  return line;
}

PlaneAxes boundary_plane(const storage::ExperimentRow& experiment) {
  const auto& boundary = boundary_of(experiment);
  return {boundary.x, boundary.y, boundary.x_range, boundary.y_range};
}

void print_boundary_results(const storage::ExperimentRow& experiment,
                            const std::vector<storage::StoredBoundary>& rows,
                            const std::string& format, std::ostream& out) {
  const auto& boundary = boundary_of(experiment);
  const std::vector<std::string> axes = grid_axes(experiment);
  const auto value_of = [](const storage::StoredBoundary& row, const std::string& axis) {
    return row.values.contains(axis) ? row.values[axis] : nlohmann::json();
  };
  if (is_json_format(format)) {
    std::vector<ordered_json> lines;
    for (const auto& row : rows) lines.push_back(boundary_row_json(experiment, row));
    print_json_rows(lines, format, out);
    return;
  }
  std::vector<TableColumn> columns{{"grid_point"}};
  for (const auto& axis : axes) columns.push_back({axis});
  for (const char* name : {"status", "level", "evaluations", "lattice_points", "stable_fraction",
                           "polylines", "vertices"})
    columns.push_back({name});
  Table table(columns);
  for (const auto& row : rows) {
    std::vector<std::string> cells{std::to_string(row.grid_point)};
    for (const auto& axis : axes) {
      const nlohmann::json value = value_of(row, axis);
      cells.push_back(value.is_null()   ? ""
                      : format == "csv" ? exact_value(value)
                                        : format_value(value));
    }
    cells.push_back(row.status);
    cells.push_back(std::to_string(row.level));
    cells.push_back(std::to_string(row.evaluations));
    cells.push_back(std::to_string(row.lattice_points));
    cells.push_back(format == "csv" ? exact_number(row.stable_fraction)
                                    : format_number(row.stable_fraction, "%.4f"));
    cells.push_back(std::to_string(row.polylines.size()));
    cells.push_back(std::to_string(vertices(row)));
    table.add_row(std::move(cells));
  }
  if (format == "csv") {
    table.print_csv(out);
    return;
  }
  std::int64_t evaluations = 0;
  for (const auto& row : rows) evaluations += row.evaluations;
  const std::int64_t n = rows.empty() ? 0 : rows.front().lattice_points;
  out << "experiment " << experiment.id << " \"" << experiment.name
      << "\": " << storage::to_string(experiment.status) << ", " << evaluations
      << " points analysed for " << rows.size() << " boundar" << (rows.size() == 1 ? "y" : "ies")
      << " in " << boundary.x << " x " << boundary.y << ", each standing for a " << n << " x " << n
      << " grid\n\n";
  table.print_aligned(out);
  out << "\nlevel: the trace's level being analysed (0 the coarse grid; levels + 1 once done); "
         "stable_fraction: the share of that grid traced stable; `--format json` gives the "
         "polylines (docs/ADAPTIVE.md).\n";
}

std::vector<PlaneBoundary> plane_boundaries(
    const storage::ExperimentRow& experiment, const std::vector<storage::StoredBoundary>& rows,
    const std::vector<std::pair<std::int64_t, core::PointStability>>& analyses) {
  const auto& boundary = boundary_of(experiment);
  const std::vector<std::string> axes = grid_axes(experiment);
  std::vector<PlaneBoundary> boundaries;
  for (const auto& row : rows) {
    PlaneBoundary drawn;
    for (const auto& axis : axes) {
      if (!drawn.name.empty()) drawn.name += ", ";
      drawn.name += axis + " = " + format_value(row.values.value(axis, nlohmann::json()));
    }
    drawn.polylines = row.polylines;
    const std::int64_t n = row.lattice_points;
    const std::int64_t first = row.grid_point * n * n;
    for (const auto& [point, stability] : analyses) {
      if (point < first || point >= first + n * n) continue;
      const int i = static_cast<int>((point - first) / n),
                j = static_cast<int>((point - first) % n);
      analysis::PlaneSample sample;
      sample.x = analysis::lattice_coordinate(boundary.x_range, i, static_cast<int>(n));
      sample.y = analysis::lattice_coordinate(boundary.y_range, j, static_cast<int>(n));
      sample.rate = core::stability_rate(stability);
      sample.stable = sample.rate < 0.0;
      drawn.samples.push_back(sample);
    }
    boundaries.push_back(std::move(drawn));
  }
  return boundaries;
}

std::string boundary_caption(const storage::ExperimentRow& experiment,
                             const std::vector<storage::StoredBoundary>& rows,
                             const FigureOptions& figure) {
  std::int64_t evaluations = 0;
  for (const auto& row : rows) evaluations += row.evaluations;
  const std::int64_t n = rows.empty() ? 0 : rows.front().lattice_points;
  return figure_caption({experiment.name, fixed_parameters(experiment),
                         std::to_string(evaluations) + " stability analyses on a " +
                             std::to_string(n) + " x " + std::to_string(n) + " lattice"},
                        conventions_line(experiment), figure);
}

}  // namespace bikeofc::cli
