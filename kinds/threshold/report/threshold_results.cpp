#include "threshold/report/threshold_results.hpp"

#include <nlohmann/json.hpp>

#include "bikeofc/spec/threshold_edges.hpp"
#include "json_output.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::ordered_json;

/// The axes of the grid points: the sweep's axes but the stimulus.
std::vector<std::string> grid_axes(const storage::ExperimentRow& experiment,
                                   const spec::ThresholdComputation& threshold) {
  std::vector<std::string> axes;
  for (const std::string& axis : experiment.axes)
    if (axis != threshold.stimulus) axes.push_back(axis);
  return axes;
}

nlohmann::json value_of(const storage::StoredThreshold& row, const std::string& axis) {
  return row.values.contains(axis) ? row.values[axis] : nlohmann::json();
}

/// "inside", or "below" / "above" when the interval reaches an end of the edge's range.
std::string range_side(const spec::ThresholdComputation& threshold,
                       const storage::StoredThreshold& row) {
  return spec::threshold_range_side(threshold, row.edge, row.interval_low, row.interval_high);
}

}  // namespace

ordered_json threshold_row_json(const storage::ExperimentRow& experiment,
                                const storage::StoredThreshold& row) {
  const auto& threshold = std::get<spec::ThresholdComputation>(experiment.computation);
  ordered_json line;
  line["grid_point"] = row.grid_point;
  for (const auto& axis : grid_axes(experiment, threshold)) line[axis] = value_of(row, axis);
  line["stimulus"] = threshold.stimulus;
  line["edge"] = row.edge;
  line["status"] = row.status;
  line["range"] = range_side(threshold, row);
  line["estimate"] = json_number(row.estimate);
  line["interval_low"] = json_number(row.interval_low);
  line["interval_high"] = json_number(row.interval_high);
  line["credibility"] = json_number(row.credibility);
  line["trials"] = row.trials;
  line["skids"] = row.skids;
  line["rounds"] = row.rounds;
  line["curve_threshold"] = json_number(row.curve_threshold);
  line["curve_slope"] = json_number(row.curve_slope);
  line["curve_lapse"] = json_number(row.curve_lapse);
  return line;
}

void print_threshold_results(const storage::ExperimentRow& experiment,
                             const std::vector<storage::StoredThreshold>& rows,
                             const std::string& format, std::ostream& out) {
  const auto& threshold = std::get<spec::ThresholdComputation>(experiment.computation);
  const std::vector<std::string> axes = grid_axes(experiment, threshold);
  if (is_json_format(format)) {
    std::vector<nlohmann::ordered_json> lines;
    for (const auto& row : rows) lines.push_back(threshold_row_json(experiment, row));
    print_json_rows(lines, format, out);
    return;
  }
  if (format == "csv") {
    std::vector<TableColumn> columns{{"grid_point"}};
    for (const auto& axis : axes) columns.push_back({axis});
    for (const char* name :
         {"edge", "status", "range", "estimate", "interval_low", "interval_high", "credibility",
          "trials", "skids", "rounds", "curve_threshold", "curve_slope", "curve_lapse"}) {
      columns.push_back({name});
    }
    Table table(columns);
    for (const auto& row : rows) {
      std::vector<std::string> cells{std::to_string(row.grid_point)};
      for (const auto& axis : axes) {
        const nlohmann::json value = value_of(row, axis);
        cells.push_back(value.is_null() ? "" : exact_value(value));
      }
      cells.push_back(row.edge);
      cells.push_back(row.status);
      cells.push_back(range_side(threshold, row));
      for (double v : {row.estimate, row.interval_low, row.interval_high, row.credibility})
        cells.push_back(exact_number(v));
      for (std::int64_t n : {row.trials, row.skids, row.rounds}) cells.push_back(std::to_string(n));
      for (double v : {row.curve_threshold, row.curve_slope, row.curve_lapse})
        cells.push_back(exact_number(v));
      table.add_row(std::move(cells));
    }
    table.print_csv(out);
    return;
  }
  std::int64_t trials = 0;
  for (const auto& row : rows) trials += row.trials;
  out << "experiment " << experiment.id << " \"" << experiment.name
      << "\": " << storage::to_string(experiment.status) << ", " << trials << " trials in "
      << rows.size() << " threshold" << (rows.size() == 1 ? "" : "s") << " (budget "
      << experiment.results_total << ")\n"
      << "threshold: the " << threshold.stimulus << " at which "
      << format_number(100.0 * threshold.shape.target, "%.4g") << "% of trials skid\n\n";
  const std::string interval = format_number(100.0 * threshold.credibility, "%.4g") + "% interval";
  std::vector<TableColumn> columns;
  for (const auto& axis : axes) columns.push_back({axis});
  for (const char* name : {"edge", threshold.stimulus.c_str(), interval.c_str(), "trials", "skids",
                           "rounds", "status"}) {
    columns.push_back({name});
  }
  Table table(columns);
  for (const auto& row : rows) {
    std::vector<std::string> cells;
    for (const auto& axis : axes) {
      const nlohmann::json value = value_of(row, axis);
      cells.push_back(value.is_null() ? "-" : format_value(value));
    }
    cells.push_back(row.edge);
    // Pinned at an end of the range: the threshold may lie beyond it.
    const std::string side = range_side(threshold, row);
    cells.push_back(side == "below"   ? "below " + format_number(row.interval_high, "%.5g")
                    : side == "above" ? "above " + format_number(row.interval_low, "%.5g")
                                      : format_number(row.estimate, "%.5g"));
    // Appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that form here.
    std::string interval_cell = "[";
    interval_cell += format_number(row.interval_low, "%.5g") + ", ";
    interval_cell += format_number(row.interval_high, "%.5g") + "]";
    cells.push_back(std::move(interval_cell));
    for (std::int64_t n : {row.trials, row.skids, row.rounds}) cells.push_back(std::to_string(n));
    cells.push_back(row.status);
    table.add_row(std::move(cells));
  }
  table.print_aligned(out);
  out << "\nestimate: the posterior median; interval: equal-tailed credible interval "
         "(docs/ADAPTIVE.md); \"below x\" / \"above x\": the interval reaches the range's end, "
         "so the threshold may lie beyond it (widen the range); `--trials` lists the trials.\n";
}

}  // namespace bikeofc::cli
