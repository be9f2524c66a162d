#include "stability/report/stability_results.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "conventions.hpp"
#include "failed_jobs_report.hpp"
#include "json_output.hpp"
#include "record_output.hpp"
#include "result_rows.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The cells of the aligned table, a summary of the fields (CSV and JSON have them all).
struct Cells {
  double radius = kNaN, abscissa = kNaN, frequency = kNaN;
  std::string stable = "", continuous_stable = "";
};

Cells cells_of(const storage::PointStabilityRow& row) {
  Cells c;
  if (!row.stability) return c;
  const core::PointStability& a = *row.stability;
  c.radius = a.sampled.spectral_radius;
  c.stable = bool_text(a.sampled.stable);
  if (a.continuous) {
    c.abscissa = a.continuous->spectral_abscissa;
    c.frequency = a.continuous->rightmost_frequency;
    c.continuous_stable = bool_text(a.continuous->stable);
  }
  return c;
}

std::optional<core::DiscreteStability> sampled_of(const storage::PointStabilityRow& row) {
  if (!row.stability) return std::nullopt;
  return row.stability->sampled;
}

std::optional<core::ContinuousStability> continuous_of(const storage::PointStabilityRow& row) {
  if (!row.stability) return std::nullopt;
  return row.stability->continuous;
}

}  // namespace

void print_stability_results(const storage::ExperimentRow& experiment,
                             const std::vector<storage::PointStabilityRow>& rows,
                             const std::string& format, std::ostream& out) {
  const std::vector<std::string>& axes = experiment.axes;
  if (is_json_format(format)) {
    std::vector<nlohmann::ordered_json> lines;
    for (const auto& row : rows) lines.push_back(point_stability_json(axes, row));
    print_json_rows(lines, format, out);
    return;
  }
  std::vector<TableColumn> columns = {{"point"}};
  for (const auto& axis : axes) columns.push_back({axis});
  const bool csv = format == "csv";
  if (csv) {
    add_columns<core::DiscreteStability>(columns);
    add_columns<core::ContinuousStability>(columns);
  } else {
    for (const char* name : {"spectral radius", "stable", "spectral_abscissa [1/s]",
                             "freq. [rad/s]", "stable (continuous)"}) {
      columns.push_back({name});
    }
  }
  Table table(columns);
  std::int64_t analysed = 0, stable = 0, continuous = 0, continuous_stable = 0;
  for (const auto& row : rows) {
    const Cells c = cells_of(row);
    analysed += row.stability ? 1 : 0;
    stable += c.stable == bool_text(true) ? 1 : 0;
    continuous += c.continuous_stable.empty() ? 0 : 1;
    continuous_stable += c.continuous_stable == bool_text(true) ? 1 : 0;
    std::vector<std::string> cells = {std::to_string(row.point)};
    for (const auto& axis : axes) {
      const bool has = row.values.contains(axis);
      cells.push_back(has ? (csv ? exact_value(row.values[axis]) : format_value(row.values[axis]))
                          : (csv ? "" : "-"));
    }
    if (csv) {
      add_cells(cells, sampled_of(row), true);
      add_cells(cells, continuous_of(row), true);
    } else {
      auto dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
      cells.insert(cells.end(), {format_number(c.radius, "%.6f"), dash(c.stable),
                                 format_number(c.abscissa, "%.4f"),
                                 format_number(c.frequency, "%.3f"), dash(c.continuous_stable)});
    }
    table.add_row(std::move(cells));
  }
  if (csv) {
    table.print_csv(out);
    return;
  }
  out << "experiment " << experiment.id << " \"" << experiment.name
      << "\" (stability): " << storage::to_string(experiment.status) << ", " << analysed << " of "
      << rows.size() << " points analysed";
  out << failed_and_retried(experiment);
  out << "\n" << conventions_line(experiment) << " (bikeofc conventions)\n\n";
  table.print_aligned(out);
  out << "\nstable: the sampled loop that the trials simulate (delays in whole control intervals), "
         "spectral "
         "radius < 1: "
      << stable << " of " << analysed << " points.";
  if (continuous > 0) {
    out << "\nstable (continuous): the PD rider's continuous-time loop with the delays as given, "
           "rightmost "
           "characteristic root in the left half-plane: "
        << continuous_stable << " of " << continuous << " points.";
  }
  out << '\n';
}

}  // namespace bikeofc::cli
