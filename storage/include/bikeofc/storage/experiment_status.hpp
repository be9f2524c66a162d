#pragma once
// The status of an experiment, spelled once. The database stores the strings of to_string
// (experiments.status, schemas/results.sql); code uses the enum.

#include <string_view>

namespace bikeofc::storage {

enum class ExperimentStatus {
  accepting,  // its points are being stored; not yet acknowledged, never run or resumed
  queued,     // stored and acknowledged; no job sent yet
  running,
  done,
  failed,  // ExperimentRow::status_message says why (e.g. a full disk)
  cancelled,
};

/// "accepting", "queued", "running", "done", "failed", "cancelled".
std::string_view to_string(ExperimentStatus status);
/// The inverse of to_string. @throws std::invalid_argument naming the text and the allowed
///         values.
ExperimentStatus experiment_status_from_string(std::string_view text);
/// done, failed or cancelled: no job of the experiment is running or will be sent unless it
/// is resumed.
bool is_finished(ExperimentStatus status);
/// queued, running or failed: what a resume continues (an experiment that failed, e.g. for
/// lack of disk space, continues once the cause is gone). Not accepting (never
/// acknowledged), done or cancelled.
bool is_resumable(ExperimentStatus status);

}  // namespace bikeofc::storage
