#pragma once
// The status of an experiment, spelled once. The database stores the strings of to_string
// (experiments.status, schemas/results.sql) but "interrupted", which readers derive
// (reported_status); code uses the enum.

#include <cstdint>
#include <string_view>
#include <vector>

namespace bikeofc::storage {

enum class ExperimentStatus {
  accepting,  // its points are being stored; not yet acknowledged, never run or resumed
  queued,     // stored and acknowledged; no job sent yet
  running,
  done,
  failed,  // ExperimentRow::status_message says why (e.g. a full disk)
  cancelled,
  // Never stored: stored as running (or queued with results stored) while no coordinator has
  // the database open, so that nothing runs it (a `bikeofc run` stopped by Ctrl-C, a
  // coordinator killed). The next coordinator on the database resumes it.
  interrupted,
};

/// "accepting", "queued", "running", "done", "failed", "cancelled", "interrupted".
std::string_view to_string(ExperimentStatus status);
/// The statuses the database stores (the CHECK list of experiments.status): to_string's
/// names of every status but interrupted, in declaration order.
std::vector<std::string_view> stored_status_names();
/// The inverse of to_string. @throws std::invalid_argument naming the text and the allowed
///         values.
ExperimentStatus experiment_status_from_string(std::string_view text);
/// done, failed or cancelled: no job of the experiment is running or will be sent unless it
/// is resumed.
bool is_finished(ExperimentStatus status);
/// queued, running, interrupted or failed: what a resume continues (an experiment that failed, e.g.
/// for lack of disk space, continues once the cause is gone). Not accepting (never acknowledged),
/// done or cancelled.
bool is_resumable(ExperimentStatus status);
/// What a reader shows of an experiment stored with `stored` and `results_done` results:
/// interrupted for running, or queued with results stored, when `coordinator_open` is false
/// (DatabaseLock::held); `stored` otherwise. Queued without results is still queued: it starts
/// with the next coordinator, as it would have.
ExperimentStatus reported_status(ExperimentStatus stored, std::int64_t results_done,
                                 bool coordinator_open);

}  // namespace bikeofc::storage
