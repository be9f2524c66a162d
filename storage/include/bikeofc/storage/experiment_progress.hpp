#pragma once
// An experiment's progress as JSON: one object of the coordinator's status reply and of
// `bikeofc status --db`, read by `bikeofc status` and `bikeofc run`. Its keys are spelled
// here once. Progress is in results of the experiment's kind: trials, or points analysed
// (spec::results_noun, under "results").

#include <nlohmann/json.hpp>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::storage::progress_key {

inline constexpr const char* id = "id";
inline constexpr const char* name = "name";
inline constexpr const char* status = "status";
inline constexpr const char* kind = "kind";        // spec::kind_name: "trials", "stability"
inline constexpr const char* results = "results";  // spec::results_noun: "trials", "analyses"
inline constexpr const char* results_done = "results_done";
inline constexpr const char* results_total = "results_total";
inline constexpr const char* results_failed = "results_failed";  // failed and still missing
// Results of failed jobs that a resumed run stored since (history; not failures).
inline constexpr const char* results_retried = "results_retried";
inline constexpr const char* rate = "rate";        // results per second (coordinator only)
inline constexpr const char* message = "message";  // why it has its status, when there is a why
inline constexpr const char* created_at = "created_at";
inline constexpr const char* updated_at = "updated_at";
// A threshold or boundary experiment's progress in its own terms (AdaptiveProgress): for a
// threshold {"rounds", "rounds_limit", "thresholds", "converged", "budget_spent"}, for a
// boundary {"levels_done", "levels", "boundaries", "traced"}; absent for a sweep.
inline constexpr const char* adaptive = "adaptive";
// Why results are missing, when some are: failed_jobs_json (coordinator and --db alike).
inline constexpr const char* failed_jobs = "failed_jobs";

}  // namespace bikeofc::storage::progress_key

namespace bikeofc::storage {

/// The progress of a stored experiment: every key above but rate and failed_jobs, message only
/// when the row has a status_message, adaptive only for a threshold or boundary experiment.
nlohmann::json progress_json(const ExperimentRow& row);

/// The failed_jobs rows of an experiment as JSON, one object per failed job: point,
/// first_trial, count, error, failed_at; and back (@throws nlohmann::json::exception on
/// another shape).
nlohmann::json failed_jobs_json(const std::vector<FailedJob>& jobs);
std::vector<FailedJob> failed_jobs_from_json(const nlohmann::json& list);

}  // namespace bikeofc::storage
