#pragma once
// Why results are missing: the failed_jobs rows of an experiment, as `status` and `results`
// show them (jobs that failed after all their attempts, grouped by error).

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

using storage::failed_jobs_json;  // the JSON of both, spelled in storage

/// ", 8 failed" (results of failed jobs still missing) and ", 8 retried" (those a resumed run
/// stored since), each when there are any: the end of a results header's stored count.
inline std::string failed_and_retried(const storage::ExperimentRow& experiment) {
  std::string text;
  if (experiment.results_failed > 0)
    text += ", " + std::to_string(experiment.results_failed) + " failed";
  if (experiment.results_retried > 0)
    text += ", " + std::to_string(experiment.results_retried) + " retried";
  return text;
}

/// One line per distinct error: "  N <results> of M points failed (points 3, 7): <error>",
/// under a line that names the experiment; nothing when there are no failed jobs.
void print_failed_jobs(std::int64_t experiment_id, const std::string& results_noun,
                       const std::vector<storage::FailedJob>& jobs, std::ostream& out);

}  // namespace bikeofc::cli
