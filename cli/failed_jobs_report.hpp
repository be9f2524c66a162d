#pragma once
// Why results are missing: the failed_jobs rows of an experiment, as `status` and `results`
// show them (jobs that failed after all their attempts, grouped by error).

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// One object per failed job: point, first_trial, count, error, failed_at.
nlohmann::json failed_jobs_json(const std::vector<storage::FailedJob>& jobs);

/// One line per distinct error: "  N <results> of M points failed (points 3, 7): <error>",
/// under a line that names the experiment; nothing when there are no failed jobs.
void print_failed_jobs(std::int64_t experiment_id, const std::string& results_noun,
                       const std::vector<storage::FailedJob>& jobs, std::ostream& out);

}  // namespace bikeofc::cli
