// The point_summary view (point_summary_view.hpp).

#include "point_summary_view.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "bikeofc/analysis/distributions.hpp"
#include "record_columns.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {

namespace {

// The view's columns (PointSummary's field list) as a file of `schema_version` has them: one
// older than version 11, read as it is, has no balance metric (no trial with one, so NULL
// mean and sd).
std::string summary_columns(std::int64_t schema_version) {
  std::string columns;
  core::for_each_field<PointSummary>([&](const auto& field) {
    if (!columns.empty()) columns += ", ";
    if (schema_version < kBalanceMetricSchemaVersion && field.name.starts_with("balance_metric")) {
      columns += field.name == "balance_metric_trials" ? "0" : "NULL";
    } else {
      columns += field.name;  // identifiers of the fixed field list, never user text
    }
  });
  return columns;
}

}  // namespace

std::vector<PointSummary> PointSummaryView::read(std::int64_t experiment_id) {
  // The aggregates are computed once, by the point_summary view that users query too; only
  // the balance metric's t interval, which needs Student's quantile, is computed here.
  std::vector<PointSummary> summaries;
  auto select = db_.cached("SELECT " + summary_columns(schema_version_) +
                           " FROM point_summary WHERE experiment_id = ? ORDER BY point");
  select->bind(1, experiment_id);
  while (select->step()) {
    PointSummary s;
    int column = 0;
    read_fields(*select, column, s);  // a NULL mean (no trials) reads as NaN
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
