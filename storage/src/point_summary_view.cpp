// The point_summary view (point_summary_view.hpp).

#include "point_summary_view.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "bikeofc/analysis/distributions.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {

std::vector<PointSummary> PointSummaryView::read(std::int64_t experiment_id) {
  // The aggregates are computed once, by the point_summary view that users query too; only
  // the balance metric's t interval, which needs Student's quantile, is computed here.
  std::vector<PointSummary> summaries;
  auto select = db_.cached(
      std::string("SELECT point, values_json, trials, skids, skid_pct, skid_ci_low, skid_ci_high, "
                  "steady_trials, "
                  "rms_cog_lean_mean, rms_cog_lean_sd, max_curvature_mean, max_curvature_sd, "
                  "max_steer_rate_mean, ") +
      (schema_version_ >= kBalanceMetricSchemaVersion
           ? "balance_metric_trials, balance_metric_mean, balance_metric_sd "
           : "0, NULL, NULL ") +
      "FROM point_summary WHERE experiment_id = ? ORDER BY point");
  select->bind(1, experiment_id);
  while (select->step()) {
    PointSummary s;
    s.point = select->column_int64(0);
    s.values = nlohmann::json::parse(select->column_text(1));
    s.trials = select->column_int64(2);
    s.skids = select->column_int64(3);
    s.skid_pct = select->column_double(4);  // NULL (no trials) reads as NaN
    s.skid_ci_low = select->column_double(5);
    s.skid_ci_high = select->column_double(6);
    s.steady_trials = select->column_int64(7);
    s.rms_cog_lean_mean = select->column_double(8);
    s.rms_cog_lean_sd = select->column_double(9);
    s.max_curvature_mean = select->column_double(10);
    s.max_curvature_sd = select->column_double(11);
    s.max_steer_rate_mean = select->column_double(12);
    s.balance_metric_trials = select->column_int64(13);
    s.balance_metric_mean = select->column_double(14);
    s.balance_metric_sd = select->column_double(15);
    s.balance_metric_ci_low = s.balance_metric_ci_high = std::numeric_limits<double>::quiet_NaN();
    if (s.balance_metric_trials >= 2) {
      const double n = static_cast<double>(s.balance_metric_trials);
      const double half =
          analysis::student_t_quantile(0.975, n - 1.0) * s.balance_metric_sd / std::sqrt(n);
      s.balance_metric_ci_low = s.balance_metric_mean - half;
      s.balance_metric_ci_high = s.balance_metric_mean + half;
    }
    summaries.push_back(std::move(s));
  }
  return summaries;
}

}  // namespace bikeofc::storage::detail
