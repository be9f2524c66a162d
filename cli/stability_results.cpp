#include "stability_results.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Cells {
  double radius = kNaN, abscissa = kNaN, frequency = kNaN, residual = kNaN, interval = kNaN;
  std::string stable = "", continuous_stable = "";
  int dimension = 0;
};

Cells cells_of(const storage::PointStabilityRow& row) {
  Cells c;
  if (!row.stability) return c;
  const core::PointStability& a = *row.stability;
  c.radius = a.sampled.spectral_radius;
  c.stable = a.sampled.stable ? "yes" : "no";
  c.dimension = a.sampled.dimension;
  c.interval = a.sampled.control_interval;
  if (a.has_continuous) {
    c.abscissa = a.spectral_abscissa;
    c.frequency = a.rightmost_frequency;
    c.continuous_stable = a.continuous_stable ? "yes" : "no";
    c.residual = a.residual;
  }
  return c;
}

}  // namespace

void print_stability_results(const storage::ExperimentRow& experiment,
                             const std::vector<storage::PointStabilityRow>& rows, const std::string& format,
                             std::ostream& out) {
  const std::vector<std::string>& axes = experiment.axes;
  if (format == "json") {
    for (const auto& row : rows) {
      const Cells c = cells_of(row);
      nlohmann::ordered_json line;
      line["point"] = row.point;
      for (const auto& axis : axes) line[axis] = row.values.contains(axis) ? row.values[axis] : nullptr;
      line["analysed"] = row.stability.has_value();
      line["spectral_radius"] = json_number(c.radius);
      line["stable"] = row.stability ? nlohmann::ordered_json(c.stable == "yes") : nullptr;
      line["dimension"] = c.dimension;
      line["control_interval"] = json_number(c.interval);
      line["spectral_abscissa"] = json_number(c.abscissa);
      line["rightmost_frequency"] = json_number(c.frequency);
      line["continuous_stable"] =
          c.continuous_stable.empty() ? nullptr : nlohmann::ordered_json(c.continuous_stable == "yes");
      line["residual"] = json_number(c.residual);
      out << line.dump() << '\n';
    }
    return;
  }
  std::vector<TableColumn> columns = {{"point"}};
  for (const auto& axis : axes) columns.push_back({axis});
  const bool csv = format == "csv";
  const char* names_csv[] = {"spectral_radius", "stable", "dimension", "control_interval", "spectral_abscissa",
                             "rightmost_frequency", "continuous_stable", "residual"};
  const char* names_table[] = {"spectral radius", "stable", "rightmost root [1/s]", "freq. [rad/s]",
                               "stable (continuous)"};
  if (csv) {
    for (const char* name : names_csv) columns.push_back({name});
  } else {
    for (const char* name : names_table) columns.push_back({name});
  }
  Table table(columns);
  std::int64_t analysed = 0, stable = 0, continuous = 0, continuous_stable = 0;
  for (const auto& row : rows) {
    const Cells c = cells_of(row);
    analysed += row.stability ? 1 : 0;
    stable += c.stable == "yes" ? 1 : 0;
    continuous += c.continuous_stable.empty() ? 0 : 1;
    continuous_stable += c.continuous_stable == "yes" ? 1 : 0;
    std::vector<std::string> cells = {std::to_string(row.point)};
    for (const auto& axis : axes) {
      const bool has = row.values.contains(axis);
      cells.push_back(has ? (csv ? exact_value(row.values[axis]) : format_value(row.values[axis])) : (csv ? "" : "-"));
    }
    if (csv) {
      cells.insert(cells.end(), {exact_number(c.radius), c.stable, row.stability ? std::to_string(c.dimension) : "",
                                 exact_number(c.interval), exact_number(c.abscissa), exact_number(c.frequency),
                                 c.continuous_stable, exact_number(c.residual)});
    } else {
      auto dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
      cells.insert(cells.end(), {format_number(c.radius, "%.6f"), dash(c.stable), format_number(c.abscissa, "%.4f"),
                                 format_number(c.frequency, "%.3f"), dash(c.continuous_stable)});
    }
    table.add_row(std::move(cells));
  }
  if (csv) {
    table.print_csv(out);
    return;
  }
  out << "experiment " << experiment.id << " \"" << experiment.name << "\" (stability): " << storage::to_string(experiment.status)
      << ", " << analysed << " of " << rows.size() << " points analysed";
  if (experiment.trials_failed > 0) out << ", " << experiment.trials_failed << " failed";
  out << "\n\n";
  table.print_aligned(out);
  out << "\nstable: the sampled loop that the trials simulate (delays in whole control intervals), spectral "
         "radius < 1: "
      << stable << " of " << analysed << " points.";
  if (continuous > 0) {
    out << "\nstable (continuous): the PD rider's continuous-time loop with the delays as given, rightmost "
           "characteristic root in the left half-plane: "
        << continuous_stable << " of " << continuous << " points.";
  }
  out << '\n';
}

}  // namespace bikeofc::cli
