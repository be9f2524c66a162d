#include "result_rows.hpp"

#include <optional>

#include "record_output.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::ordered_json;

void add_axes(ordered_json& row, const std::vector<std::string>& axes,
              const nlohmann::json& values) {
  for (const auto& axis : axes) row[axis] = values.contains(axis) ? values[axis] : nullptr;
}

}  // namespace

ordered_json point_summary_json(const std::vector<std::string>& axes,
                                const storage::PointSummary& s) {
  ordered_json row;
  row["point"] = s.point;
  add_axes(row, axes, s.values);
  row["trials"] = s.trials;
  row["skids"] = s.skids;
  row["skid_pct"] = json_number(s.skid_pct);
  row["skid_ci_low"] = json_number(s.skid_ci_low);
  row["skid_ci_high"] = json_number(s.skid_ci_high);
  row["steady_trials"] = s.steady_trials;
  row["rms_cog_lean_mean"] = json_number(s.rms_cog_lean_mean);
  row["rms_cog_lean_sd"] = json_number(s.rms_cog_lean_sd);
  row["max_curvature_mean"] = json_number(s.max_curvature_mean);
  row["max_curvature_sd"] = json_number(s.max_curvature_sd);
  row["max_steer_rate_mean"] = json_number(s.max_steer_rate_mean);
  row["balance_metric_trials"] = s.balance_metric_trials;
  row["balance_metric_mean"] = json_number(s.balance_metric_mean);
  row["balance_metric_sd"] = json_number(s.balance_metric_sd);
  row["balance_metric_ci_low"] = json_number(s.balance_metric_ci_low);
  row["balance_metric_ci_high"] = json_number(s.balance_metric_ci_high);
  return row;
}

ordered_json point_stability_json(const std::vector<std::string>& axes,
                                  const storage::PointStabilityRow& row) {
  ordered_json line;
  line["point"] = row.point;
  add_axes(line, axes, row.values);
  line["analysed"] = row.stability.has_value();
  add_json_fields(line, row.stability ? std::optional(row.stability->sampled) : std::nullopt);
  add_json_fields(line, row.stability ? row.stability->continuous : std::nullopt);
  return line;
}

}  // namespace bikeofc::cli
